// meo_motion_load_options (include/meo/meo_motion.h) into the C++ reader's MotionReadOptions, for
// meo_motion_load and meo_motion_load_memory (docs/C_API.md, "Load options").
#pragma once

#include <string>

#include "meo/core/io/motion_file.hpp"
#include "meo/meo.h"

namespace meo::capi {

// Reads `opts` (NULL = defaults) into *out. The version is checked before any other field is read,
// and only the fields that version has are read (a version 1 struct is smaller than version 2's).
// An unknown version is MEO_ERROR_UNSUPPORTED naming the known ones; a sample_fps that is negative
// or not finite is MEO_ERROR_INVALID_ARGUMENT. `function` names the caller in messages.
meo_status read_load_options(const char* function, const meo_motion_load_options* opts, MotionReadOptions* out);

// Refuses options that do not apply to `format` (the table in include/meo/meo_motion.h), so that
// none is silently ignored: BVH with animation, skin or sample_fps; glTF with fps_override or a
// unit_scale other than 0 or 1; FBX with fps_override or skin. `name` is the file's (or buffer's)
// name for the message.
meo_status check_load_options(const char* function, MotionFormat format, const MotionReadOptions& o,
                              const std::string& name);

}  // namespace meo::capi
