/* A host's whole round trip without the file system: its skeleton and clip in as arrays, a
 * plain-language edit, the edited clip out as arrays on its own skeleton, and BVH text in and out
 * of memory (docs/C_API.md, "In-memory motions").
 *
 * The clip file is read only to obtain realistic arrays (through the read-back API); the check
 * then runs the same edit on the motion loaded from the file and compares the two results.
 * Usage: example_c_in_memory CLIP.bvh [INSTRUCTION] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "meo/meo.h"

static const double kTolerance = 1e-6;

/* A clip as a host holds it: lengths in its own unit (unit_scale metres each). */
typedef struct host_clip {
  int32_t joints, frames;
  double fps, unit_scale;
  const char** names; /* owned by the motion they were read from */
  int32_t* parents;
  double* offsets;      /* joints * 3, host units */
  double* rotations;    /* frames * joints * 4, (x, y, z, w) */
  double* translations; /* frames * 3, host units */
} host_clip;

static void clip_free(host_clip* c) {
  free((void*)c->names);
  free(c->parents);
  free(c->offsets);
  free(c->rotations);
  free(c->translations);
  memset(c, 0, sizeof *c);
}

/* Reads every array of `m` back; lengths are divided by `unit_scale` (metres per host unit). */
static int clip_read(host_clip* c, const meo_motion* m, double unit_scale) {
  size_t n_rot, i;
  int32_t j;
  memset(c, 0, sizeof *c);
  c->joints = meo_motion_joint_count(m);
  c->frames = meo_motion_frame_count(m);
  c->fps = meo_motion_fps(m);
  c->unit_scale = unit_scale;
  n_rot = (size_t)c->frames * (size_t)c->joints * 4;
  c->names = malloc(sizeof(char*) * (size_t)c->joints);
  c->parents = malloc(sizeof(int32_t) * (size_t)c->joints);
  c->offsets = malloc(sizeof(double) * (size_t)c->joints * 3);
  c->rotations = malloc(sizeof(double) * n_rot);
  c->translations = malloc(sizeof(double) * (size_t)c->frames * 3);
  if (!c->names || !c->parents || !c->offsets || !c->rotations || !c->translations) {
    fprintf(stderr, "error: out of memory\n");
    return 0;
  }
  for (j = 0; j < c->joints; ++j) c->names[j] = meo_motion_joint_name(m, j);
  if (meo_motion_parents(c->parents, (size_t)c->joints, m) != MEO_OK) return 0;
  if (meo_motion_rest_offsets(c->offsets, (size_t)c->joints * 3, m) != MEO_OK) return 0;
  if (meo_motion_local_rotations(c->rotations, n_rot, m, 0, c->frames, NULL) != MEO_OK) return 0;
  if (meo_motion_root_translations(c->translations, (size_t)c->frames * 3, m, 0, c->frames) != MEO_OK) return 0;
  for (i = 0; i < (size_t)c->joints * 3; ++i) c->offsets[i] /= unit_scale;
  for (i = 0; i < (size_t)c->frames * 3; ++i) c->translations[i] /= unit_scale;
  return 1;
}

/* Largest differences between two clips; 0 when their shapes or joints differ. q and -q are the
 * same rotation, so each quaternion is compared with the sign that matches. */
static int clip_compare(const host_clip* a, const host_clip* b, double* max_rot, double* max_len) {
  size_t i, q;
  int32_t j;
  *max_rot = 0;
  *max_len = 0;
  if (a->joints != b->joints || a->frames != b->frames || a->fps != b->fps) {
    fprintf(stderr, "mismatch: %d joints x %d frames at %g fps vs %d x %d at %g\n", (int)a->joints, (int)a->frames,
            a->fps, (int)b->joints, (int)b->frames, b->fps);
    return 0;
  }
  for (j = 0; j < a->joints; ++j) {
    if (strcmp(a->names[j], b->names[j]) != 0 || a->parents[j] != b->parents[j]) {
      fprintf(stderr, "mismatch: joint %d is '%s' (parent %d) vs '%s' (parent %d)\n", (int)j, a->names[j],
              (int)a->parents[j], b->names[j], (int)b->parents[j]);
      return 0;
    }
  }
  for (q = 0; q < (size_t)a->frames * (size_t)a->joints; ++q) {
    const double* x = a->rotations + q * 4;
    const double* y = b->rotations + q * 4;
    const double sign = x[0] * y[0] + x[1] * y[1] + x[2] * y[2] + x[3] * y[3] < 0 ? -1.0 : 1.0;
    for (i = 0; i < 4; ++i) {
      const double d = fabs(x[i] - sign * y[i]);
      if (d > *max_rot) *max_rot = d;
    }
  }
  /* Lengths compared in metres. */
  for (i = 0; i < (size_t)a->joints * 3; ++i) {
    const double d = fabs(a->offsets[i] * a->unit_scale - b->offsets[i] * b->unit_scale);
    if (d > *max_len) *max_len = d;
  }
  for (i = 0; i < (size_t)a->frames * 3; ++i) {
    const double d = fabs(a->translations[i] * a->unit_scale - b->translations[i] * b->unit_scale);
    if (d > *max_len) *max_len = d;
  }
  return 1;
}

/* Starts a spline-infill session on `clip`, runs `instruction`, returns the result on the clip's
 * own rig (*out, free with meo_motion_free). */
static int edit(meo_motion** out, const meo_motion* clip, const char* instruction) {
  meo_session_options opts = MEO_SESSION_OPTIONS_INIT;
  meo_session* session = NULL;
  int32_t index = 0;
  int ok = 0;
  opts.infiller = "spline";
  *out = NULL;
  if (meo_session_create(&session, clip, &opts) != MEO_OK) goto done;
  if (meo_session_edit_text(&index, session, instruction, NULL, NULL) != MEO_OK) goto done;
  if (meo_session_motion(out, session, index, 1) != MEO_OK) goto done;
  ok = 1;
done:
  meo_session_free(session); /* the returned motion is a handle of its own */
  return ok;
}

int main(int argc, char** argv) {
  const char* instruction = argc > 2 ? argv[2] : "raise your right hand";
  meo_motion* file_clip = NULL;   /* read from the file: only a source of realistic arrays */
  meo_motion* host_motion = NULL; /* made from the host's arrays */
  meo_motion* edited = NULL;      /* the in-memory edit, on the host's rig */
  meo_motion* edited_file = NULL; /* the same edit through the file-based path */
  meo_motion* reloaded = NULL;    /* edited -> BVH text -> motion */
  meo_skeleton_desc desc = MEO_SKELETON_DESC_INIT;
  meo_motion_load_options load_opts = MEO_MOTION_LOAD_OPTIONS_INIT;
  host_clip source, result, expected, back;
  char* bvh = NULL;
  size_t bvh_size = 0;
  double rot_edit = 0, len_edit = 0, len_src = 0, rot_bvh = 0, len_bvh = 0, moved = 0;
  int rc = 1;
  memset(&source, 0, sizeof source);
  memset(&result, 0, sizeof result);
  memset(&expected, 0, sizeof expected);
  memset(&back, 0, sizeof back);
  if (argc < 2) {
    fprintf(stderr, "usage: %s CLIP.bvh [INSTRUCTION]\n", argv[0]);
    return 2;
  }

  /* 1. The host's arrays (here from a real clip), in the clip's own unit. */
  if (meo_motion_load(&file_clip, argv[1], NULL) != MEO_OK) goto fail;
  if (!clip_read(&source, file_clip, meo_motion_unit_scale(file_clip))) goto fail;
  printf("host clip: %d joints, %d frames at %g fps, %g m per unit\n", (int)source.joints, (int)source.frames,
         source.fps, source.unit_scale);

  /* 2. Skeleton and clip in; meo copies the arrays. */
  desc.joint_count = source.joints;
  desc.names = source.names;
  desc.parents = source.parents;
  desc.rest_offsets = source.offsets;
  desc.unit_scale = source.unit_scale;
  if (meo_motion_create(&host_motion, &desc, source.fps, source.frames, source.rotations,
                        (size_t)source.frames * (size_t)source.joints * 4, source.translations,
                        (size_t)source.frames * 3) != MEO_OK)
    goto fail;

  /* 3. The edit, and the edited clip out on the host's own skeleton and unit. */
  if (!edit(&edited, host_motion, instruction)) goto fail;
  if (!clip_read(&result, edited, meo_motion_unit_scale(edited))) goto fail;

  /* 4. The same edit through the file-based path. */
  if (!edit(&edited_file, file_clip, instruction)) goto fail;
  if (!clip_read(&expected, edited_file, meo_motion_unit_scale(edited_file))) goto fail;
  if (!clip_compare(&result, &expected, &rot_edit, &len_edit)) goto mismatch;
  printf("in-memory edit vs file edit: max |d quaternion| %.3g, max |d length| %.3g m\n", rot_edit, len_edit);

  /* The edit did something. */
  if (!clip_compare(&result, &source, &moved, &len_src)) goto mismatch;
  printf("edit \"%s\": changed the clip by up to %.3g (quaternion component), %.3g m\n", instruction, moved, len_src);

  /* 5. BVH text out of and back into memory. */
  if (meo_motion_save_memory(&bvh, &bvh_size, edited) != MEO_OK) goto fail;
  load_opts.unit_scale = meo_motion_unit_scale(edited); /* BVH text names no unit */
  if (meo_motion_load_memory(&reloaded, bvh, bvh_size, "edited clip", &load_opts) != MEO_OK) goto fail;
  if (!clip_read(&back, reloaded, meo_motion_unit_scale(reloaded))) goto fail;
  if (!clip_compare(&back, &result, &rot_bvh, &len_bvh)) goto mismatch;
  printf("BVH save_memory -> load_memory (%lu bytes): max |d quaternion| %.3g, max |d length| %.3g m\n",
         (unsigned long)bvh_size, rot_bvh, len_bvh);

  if (rot_edit > kTolerance || len_edit > kTolerance || rot_bvh > kTolerance || len_bvh > kTolerance) goto mismatch;
  if (moved < 1e-3) {
    fprintf(stderr, "the edit changed nothing\n");
    goto mismatch;
  }
  printf("in_memory: PASSED (tolerance %g)\n", kTolerance);
  rc = 0;
  goto done;
mismatch:
  printf("in_memory: FAILED (tolerance %g)\n", kTolerance);
  goto done;
fail:
  fprintf(stderr, "error: %s\n", meo_last_error_message());
  printf("in_memory: FAILED\n");
done:
  meo_string_free(bvh);
  clip_free(&back);
  clip_free(&expected);
  clip_free(&result);
  clip_free(&source);
  meo_motion_free(reloaded);
  meo_motion_free(edited_file);
  meo_motion_free(edited);
  meo_motion_free(host_motion);
  meo_motion_free(file_clip);
  return rc;
}
