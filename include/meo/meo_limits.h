/*
 * meo: process-wide resource limits (docs/LIMITS.md).
 *
 * Every input that decides how much memory meo allocates (a BVH header, a program, a retiming, an
 * output text, a session's kept motions) is checked against these before the allocation; past a limit
 * the call fails with a status (MEO_ERROR_PARSE for a file's content, MEO_ERROR_OUT_OF_RANGE
 * otherwise) whose message names the limit, its value and how to raise it.
 *
 * Names: "frames", "joints", "channels", "frame_joints", "program_bytes", "bvh_output_bytes",
 * "bvh_value", "min_fps", "max_fps", "min_unit_scale", "max_unit_scale", "session_bytes", "json_depth",
 * "animation_keys", "node_depth".
 *
 * Thread safety: both functions may be called from any thread at any time; a change applies to calls
 * started after it.
 */
#ifndef MEO_LIMITS_H
#define MEO_LIMITS_H

#include "meo_common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The current value of limit `name` into *out. Errors: MEO_ERROR_INVALID_ARGUMENT for NULL or an
 * unknown name (the message lists the names). */
MEO_API meo_status meo_limit_get(double* out, const char* name);

/* Sets limit `name`. Counts must be whole positive numbers ("session_bytes" may be 0: no budget, only
 * when asked for; its default is 256 MiB);
 * min_ limits must not pass their max_. Errors: MEO_ERROR_INVALID_ARGUMENT (nothing changes). */
MEO_API meo_status meo_limit_set(const char* name, double value);

#ifdef __cplusplus
}
#endif

#endif /* MEO_LIMITS_H */
