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

/* Version 2 appended animation, skin and sample_fps; a caller built against version 1 passes the
 * smaller version 1 struct, which keeps working (meo reads only the fields its version has). */
/* Start from MEO_MOTION_LOAD_OPTIONS_INIT or meo_motion_load_options_init(): a struct whose
 * version is set by hand and whose newer fields are left uninitialised is read with garbage
 * pointers in animation / skin. */
#define MEO_MOTION_LOAD_OPTIONS_VERSION 2

/* Which fields apply to which format (docs/C_API.md, "Load options"); a field set for a format it
 * does not apply to is refused (MEO_ERROR_INVALID_ARGUMENT naming the field), never ignored:
 *
 *   field          BVH                         glTF / GLB                     FBX
 *   fps_override   yes                         refused                        refused
 *   unit_scale     yes                         0 or 1 only (glTF is metres)   yes (overrides the file's unit)
 *   animation      refused (one per file)      yes                            yes
 *   skin           refused                     yes                            refused
 *   sample_fps     refused (use fps_override)  yes                            yes
 */
typedef struct meo_motion_load_options {
  unsigned int version; /* MEO_MOTION_LOAD_OPTIONS_VERSION (1 or 2) */
  /* ---- version 1 ---- */
  /* BVH: frame rate to use instead of the file header's (some files state it wrongly). 0 = header. */
  double fps_override;
  /* Metres per file unit (0.01 for centimetres). 0 = BVH: detect from the skeleton's size; FBX: the
   * file's own unit setting; glTF: metres. */
  double unit_scale;
  /* ---- version 2 ---- */
  /* glTF/FBX: the animation to read, by name or zero-based index as text ("1"). glTF matches a
   * name first (an animation named "1" wins over index 1), FBX an index first, and FBX also
   * matches the part after the last '|' of Blender's "Armature|Action". NULL or "" = the first.
   * A name or index the file lacks is MEO_ERROR_INVALID_ARGUMENT, the message listing the file's
   * animations ("0 'walk', 1 'run'"). */
  const char* animation;
  /* glTF: the skin whose joints form the skeleton, by name or zero-based index as text, matched
   * like `animation`. NULL or "" = the first skin (the animated node hierarchy when the file has
   * none). A skin the file lacks is MEO_ERROR_INVALID_ARGUMENT listing the file's skins. */
  const char* skin;
  /* glTF/FBX: frames per second the keys are resampled to (within the frame rate limits of
   * docs/LIMITS.md). 0 = detected: glTF from the key times (the median key interval, snapped to a
   * whole rate), FBX from the file's frame rate, 30 when they do not tell. */
  double sample_fps;
} meo_motion_load_options;

#define MEO_MOTION_LOAD_OPTIONS_INIT \
  { MEO_MOTION_LOAD_OPTIONS_VERSION, 0.0, 0.0, NULL, NULL, 0.0 }

/* Fills `opts` with the defaults of `version` (1 or 2), writing only the fields that version has
 * (a version 1 struct is smaller). MEO_ERROR_INVALID_ARGUMENT for NULL; MEO_ERROR_UNSUPPORTED for
 * another version, the message naming the versions this library knows. */
MEO_API meo_status meo_motion_load_options_init(meo_motion_load_options* opts, unsigned int version);

/* Loads a motion in the format the path's extension names: .bvh, .gltf/.glb (glTF 2.0: the
 * chosen animation and skin, resampled to sample_fps), .fbx (through the FBX module). `opts` may
 * be NULL for defaults; its version (1 or 2) is checked before any other field is read, another
 * version is MEO_ERROR_UNSUPPORTED. Which options apply to which format: the table above. On
 * success *out receives a new motion (free with meo_motion_free); on failure *out is set to NULL
 * and the last error names the file, the line and the problem. */
MEO_API meo_status meo_motion_load(meo_motion** out, const char* path, const meo_motion_load_options* opts);

/* Writes `motion` in the format the path's extension names: .bvh (in the units and channel layout
 * it was read with), .gltf or .glb (glTF 2.0, metres, Y up); another extension is
 * MEO_ERROR_INVALID_ARGUMENT naming the supported ones (FBX is read only). The file is written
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

/* ---- In-memory motions (no file system) ----------------------------------------------------
 *
 * Conventions of the array functions below:
 *  - Rotations are unit quaternions stored as 4 doubles in the order (x, y, z, w), the order of
 *    glTF, three.js, Unity and Unreal. A rotation is local: joint j's rotation relative to its
 *    parent's frame, applied after the joint's rest offset (world = parent_world * T(offset) * R).
 *  - Arrays are frame-major: rotations[(f * joint_count + j) * 4 + c]; root translations
 *    [f * 3 + axis]; rest offsets [j * 3 + axis].
 *  - Lengths given to meo_motion_create are in the skeleton's units (unit_scale metres each);
 *    lengths read back are always metres (meo_motion_unit_scale gives metres per source unit,
 *    so a host in centimetres divides by it).
 *  - Every buffer comes with its length in elements (doubles or int32); a length that does not
 *    match what the call needs is MEO_ERROR_INVALID_ARGUMENT (create) or MEO_ERROR_OUT_OF_RANGE
 *    (read back into a buffer too small), naming the argument.
 *  - Ownership: meo copies every array it is given; the caller keeps and frees its own buffers.
 *    A new meo_motion belongs to the caller (meo_motion_free). */

#define MEO_SKELETON_DESC_VERSION 1

typedef struct meo_skeleton_desc {
  unsigned int version; /* MEO_SKELETON_DESC_VERSION */
  int32_t joint_count;  /* at least 1 */
  /* joint_count unique, non-empty names (copied); no control characters or braces and no leading
   * or trailing space, so that they survive a BVH save and load. */
  const char* const* names;
  /* joint_count parents: parents[0] = -1 (the root), and 0 <= parents[j] < j for j > 0 (a parent
   * precedes its children: depth-first or breadth-first order both qualify; BVH text is always
   * written depth-first, so only a depth-first order keeps its joint indices through
   * meo_motion_save_memory -> meo_motion_load_memory). */
  const int32_t* parents;
  /* joint_count * 3 rest offsets from the parent, in units of `unit_scale`. */
  const double* rest_offsets;
  /* Optional (NULL: identity): joint_count * 4 rest rotations (x, y, z, w) for rigs whose bind
   * pose has rotated joints (glTF, FBX). meo composes them into the motion:
   * meo's local rotation = rest_rotation * the host's local rotation. Read back with
   * meo_motion_local_rotations passing the same rest rotations to get the host's values again. */
  const double* rest_rotations;
  /* Metres per unit of rest_offsets and root translations (0.01 for centimetres); 0 = 1. */
  double unit_scale;
} meo_skeleton_desc;

#define MEO_SKELETON_DESC_INIT \
  { MEO_SKELETON_DESC_VERSION, 0, NULL, NULL, NULL, NULL, 1.0 }

/* Creates a motion from arrays. `local_rotations`: frame_count * joint_count * 4 doubles
 * (`rotations_len` of them), unit quaternions (x, y, z, w) (normalised when within 1e-3 of unit
 * length, else rejected). `root_translations`: frame_count * 3 doubles (`translations_len`), the
 * root's position in the skeleton's units (it replaces the root's rest offset). `fps` in
 * [1, 10000]. Errors (MEO_ERROR_INVALID_ARGUMENT, naming the argument and, for values, the
 * frame/joint): NULL arrays, mismatched lengths, NaN/Inf, non-unit quaternions, zero joints or
 * more than the `joints` limit, a parent cycle or forward reference, duplicate or empty names, fps
 * out of range, frame_count < 1 or past the `frames` or `frame_joints` limit (by default 10^6
 * frames and 5e7 frames x joints; meo_limit_set, docs/LIMITS.md). The motion saves as BVH with
 * position channels on the root and ZXY rotation channels on every joint, except that a leaf
 * named as meo names a BVH End Site ("<parent>_End", its parent's second "<parent>_End2", ...)
 * whose rotation is the identity in every frame is written as an End Site; so a motion made from
 * the arrays of a loaded BVH saves with that file's End Sites, and save -> load gives back the
 * same names and parents. */
MEO_API meo_status meo_motion_create(meo_motion** out, const meo_skeleton_desc* skeleton, double fps,
                                     int32_t frame_count, const double* local_rotations, size_t rotations_len,
                                     const double* root_translations, size_t translations_len);

/* Metres per unit of the motion's source (the BVH file's or the meo_skeleton_desc's); 0 for NULL. */
MEO_API double meo_motion_unit_scale(const meo_motion* motion);

/* Parents of every joint into out[0 .. joint_count) (-1 for the root). `out_len` in int32s. */
MEO_API meo_status meo_motion_parents(int32_t* out, size_t out_len, const meo_motion* motion);

/* Rest offsets (metres) of every joint: out[j * 3 + axis]. `out_len` in doubles. */
MEO_API meo_status meo_motion_rest_offsets(double* out, size_t out_len, const meo_motion* motion);

/* Local rotations (x, y, z, w) of frames [first_frame, first_frame + frame_count):
 * out[((f - first_frame) * joint_count + j) * 4 + c]. `rest_rotations` (may be NULL): the
 * joint_count * 4 rest rotations given to meo_motion_create; when given, the values returned are
 * rest_rotation^-1 * meo's local rotation (the host's convention). */
MEO_API meo_status meo_motion_local_rotations(double* out, size_t out_len, const meo_motion* motion,
                                              int32_t first_frame, int32_t frame_count, const double* rest_rotations);

/* Root translation (metres) of frames [first_frame, first_frame + frame_count): out[f * 3 + axis]
 * (a root without position channels gives its rest offset).
 * (Joints other than the root that carry BVH position channels keep their translations inside
 * the motion; they are written back by meo_motion_save/_save_memory.) */
MEO_API meo_status meo_motion_root_translations(double* out, size_t out_len, const meo_motion* motion,
                                                int32_t first_frame, int32_t frame_count);

/* Loads a motion from `size` bytes at `data` (copied; need not be NUL-terminated):
 *  - GLB (binary glTF) when the bytes start with the magic "glTF";
 *  - glTF JSON when `name` ends in ".gltf" (case-insensitive); its buffers must be embedded as
 *    data: URIs: an external buffer URI is MEO_ERROR_PARSE naming it (no file is read);
 *  - otherwise BVH text. FBX is read from files only: FBX bytes, or a name ending in ".fbx", are
 *    MEO_ERROR_UNSUPPORTED; a name ending in ".glb" on bytes without the magic is MEO_ERROR_PARSE.
 * `name` (may be NULL) is used in error messages in place of a file name. Same options (and the
 * same refusals by format) and errors as meo_motion_load; a truncated BVH is MEO_ERROR_PARSE
 * naming the line, a truncated or corrupt GLB is MEO_ERROR_PARSE naming the problem. */
MEO_API meo_status meo_motion_load_memory(meo_motion** out, const void* data, size_t size, const char* name,
                                          const meo_motion_load_options* opts);

/* Writes `motion` as BVH text into a new buffer: *out (NUL-terminated, free with
 * meo_string_free) and *out_size (bytes, without the NUL; may be NULL). Lengths are in the
 * motion's source unit; BVH names no unit, so load the text back with options.unit_scale =
 * meo_motion_unit_scale(motion) to get the same motion (0 detects a unit from the skeleton's
 * size, which can pick another one for a small or unusual skeleton). */
MEO_API meo_status meo_motion_save_memory(char** out, size_t* out_size, const meo_motion* motion);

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
