/*
 * meo: motions (load, save, inspect, retarget to the canonical body).
 *
 * A meo_motion is an immutable animation clip: a skeleton (joints, parents, rest offsets,
 * channel layout) and per-frame joint rotations and translations. Lengths are metres, time is
 * seconds; Y is up. BVH End Sites appear as joints named "<parent>_End".
 *
 * Thread safety: a meo_motion is never modified after creation; any number of threads may read
 * the same motion at once. Freeing it while another thread reads it is an error.
 */
#ifndef MEO_MOTION_H
#define MEO_MOTION_H

#include "meo_common.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct meo_motion meo_motion;

#define MEO_MOTION_LOAD_OPTIONS_VERSION 1

typedef struct meo_motion_load_options {
  unsigned int version; /* MEO_MOTION_LOAD_OPTIONS_VERSION */
  /* Frame rate to use instead of the file header's (some files state it wrongly). 0 = header. */
  double fps_override;
  /* Metres per file unit (0.01 for centimetres). 0 = detect from the skeleton's size. */
  double unit_scale;
} meo_motion_load_options;

#define MEO_MOTION_LOAD_OPTIONS_INIT \
  { MEO_MOTION_LOAD_OPTIONS_VERSION, 0.0, 0.0 }

/* Fills `opts` with defaults. Returns MEO_ERROR_INVALID_ARGUMENT for NULL or an unknown version. */
MEO_API meo_status meo_motion_load_options_init(meo_motion_load_options* opts, unsigned int version);

/* Loads a BVH file. `opts` may be NULL for defaults. On success *out receives a new motion
 * (free with meo_motion_free); on failure *out is set to NULL and the last error names the file,
 * the line and the problem. */
MEO_API meo_status meo_motion_load(meo_motion** out, const char* path, const meo_motion_load_options* opts);

/* Writes `motion` as BVH, in the units and channel layout it was read with. The file is written
 * to a temporary name and renamed, so an existing file is never left half-written. */
MEO_API meo_status meo_motion_save(const meo_motion* motion, const char* path);

/* Releases a motion. Accepts NULL. */
MEO_API void meo_motion_free(meo_motion* motion);

/* Number of frames (0 for NULL). */
MEO_API int32_t meo_motion_frame_count(const meo_motion* motion);

/* Frame rate in frames per second (0 for NULL). */
MEO_API double meo_motion_fps(const meo_motion* motion);

/* Number of joints, End Sites included (0 for NULL). */
MEO_API int32_t meo_motion_joint_count(const meo_motion* motion);

/* Name of joint `index`; NULL when out of range. The string belongs to the motion. */
MEO_API const char* meo_motion_joint_name(const meo_motion* motion, int32_t index);

/* Parent of joint `index` (-1 for the root); -2 when out of range. */
MEO_API int32_t meo_motion_joint_parent(const meo_motion* motion, int32_t index);

/* World positions (metres) of every joint for frames [first_frame, first_frame + frame_count):
 * out[((f - first_frame) * joint_count + j) * 3 + axis]. `out_len` is the number of doubles
 * `out` can hold; it must be at least frame_count * joint_count * 3. */
MEO_API meo_status meo_motion_joint_positions(double* out, size_t out_len, const meo_motion* motion,
                                              int32_t first_frame, int32_t frame_count);

#define MEO_RETARGET_OPTIONS_VERSION 1

typedef struct meo_retarget_options {
  unsigned int version; /* MEO_RETARGET_OPTIONS_VERSION */
  /* Built-in rig name ("cc", "daz", "cmu31", "bandai", "mixamo", "smpl"), or NULL to detect
   * from joint names. */
  const char* rig;
  /* Path of a JSON rig map; overrides `rig` when not NULL. */
  const char* rig_map_path;
  /* Non-zero: move the motion vertically so the floor is at y = 0 (default 1). */
  int ground;
} meo_retarget_options;

#define MEO_RETARGET_OPTIONS_INIT \
  { MEO_RETARGET_OPTIONS_VERSION, NULL, NULL, 1 }

MEO_API meo_status meo_retarget_options_init(meo_retarget_options* opts, unsigned int version);

/* Maps `source` onto the canonical 22-joint body (SMPL topology, T-pose rest, the character's
 * own bone lengths). `opts` may be NULL. *out receives a new motion with joints pelvis,
 * left_hip, ..., right_wrist, same frame rate and frame count. MEO_ERROR_RIG when the rig is
 * not recognised; the message lists the joints that could not be mapped. */
MEO_API meo_status meo_motion_retarget(meo_motion** out, const meo_motion* source, const meo_retarget_options* opts);

/* Name of the rig a retargeted motion was mapped from ("daz", ...); "" for other motions. */
MEO_API const char* meo_motion_rig_name(const meo_motion* motion);

#ifdef __cplusplus
}
#endif

#endif /* MEO_MOTION_H */
