/*
 * meo: in-betweening. Regenerates the frames strictly inside a gap (from, to) of a clip; the
 * frames outside the gap and the frames at the keys are kept bit for bit. The gap is infilled on
 * the canonical body and written back onto the clip's own skeleton the way edits are (docs/C_API.md,
 * "In-betweening"; docs/ENGINE.md, "In-betweening").
 *
 * Thread safety: meo_motion_inbetween only reads its inputs; calls on any threads may run at once
 * (the diffusion model, when used, is loaded once per process and shared).
 */
#ifndef MEO_INBETWEEN_H
#define MEO_INBETWEEN_H

#include "meo_common.h"
#include "meo_model.h"
#include "meo_motion.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MEO_INBETWEEN_OPTIONS_VERSION 1

typedef struct meo_inbetween_options {
  unsigned int version; /* MEO_INBETWEEN_OPTIONS_VERSION */
  /* The gap's known ends, seconds from the clip's first frame (rounded to the nearest frame);
   * from_seconds < to_seconds, both inside the clip, at least one frame strictly between them. */
  double from_seconds;
  double to_seconds;
  /* Times (seconds) strictly inside the gap whose frames are kept as the clip has them; NULL
   * when key_count is 0. */
  const double* keys;
  size_t key_count;
  /* "auto" (NULL: the default; the spline, see docs/C_API.md), "diffusion" or "spline". */
  const char* infiller;
  /* A loaded model for "diffusion"; NULL: model_dir, else the default lookup. */
  const meo_model* model;
  const char* model_dir;
  /* DDIM steps per model, 0 for the model's default, at most 1000. */
  int32_t diffusion_steps;
  /* As in meo_retarget_options, for a motion on its own rig: a built-in rig name or a JSON rig
   * map path; both NULL: detect from joint names. Ignored for a canonical motion. */
  const char* rig;
  const char* rig_map_path;
} meo_inbetween_options;

#define MEO_INBETWEEN_OPTIONS_INIT \
  { MEO_INBETWEEN_OPTIONS_VERSION, 0.0, 0.0, NULL, 0, NULL, NULL, NULL, 0, NULL, NULL }

/* Fills `opts` with defaults. MEO_ERROR_INVALID_ARGUMENT for NULL, MEO_ERROR_UNSUPPORTED for an
 * unknown version. */
MEO_API meo_status meo_inbetween_options_init(meo_inbetween_options* opts, unsigned int version);

/* *out receives a new motion on the same skeleton as `motion` (its own rig, or the canonical body
 * when `motion` is canonical) with the frames strictly inside the gap regenerated; free it with
 * meo_motion_free. Errors (the message names the option and the clip's range):
 * MEO_ERROR_INVALID_ARGUMENT for from >= to, a time outside the clip, no frame inside the gap, a
 * key outside the gap, a bad infiller name or step count; MEO_ERROR_RIG for an unknown rig; the
 * model's errors for infiller "diffusion" (MEO_ERROR_UNSUPPORTED without the diffusion module). */
MEO_API meo_status meo_motion_inbetween(meo_motion** out, const meo_motion* motion, const meo_inbetween_options* opts);

#ifdef __cplusplus
}
#endif

#endif /* MEO_INBETWEEN_H */
