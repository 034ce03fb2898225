// Shared pieces of the C shims: handle definitions, the thread-local error, and the exception
// guard that keeps C++ exceptions from crossing the C boundary.
#pragma once

#include <exception>
#include <memory>
#include <new>
#include <optional>
#include <string>

#include "meo/core/motion.hpp"
#include "meo/core/rig/retarget.hpp"
#include "meo/core/status.hpp"
#include "meo/meo.h"

struct meo_motion {
  meo::Motion motion;
  std::optional<meo::RigBinding> binding;  // set for motions made by meo_motion_retarget
};

namespace meo::capi {

void set_error(const std::string& message);
void clear_error();
const char* last_error();
meo_status to_c(const Status& s);  // records the message when not ok

// Runs `body` (returning meo_status); turns exceptions into MEO_ERROR_INTERNAL/NO memory.
template <typename F>
meo_status guarded(const char* function, F&& body) noexcept {
  try {
    clear_error();
    return body();
  } catch (const std::bad_alloc&) {
    set_error(std::string(function) + ": out of memory");
    return MEO_ERROR_INTERNAL;
  } catch (const std::exception& e) {
    set_error(std::string(function) + ": internal error: " + e.what());
    return MEO_ERROR_INTERNAL;
  } catch (...) {
    set_error(std::string(function) + ": internal error");
    return MEO_ERROR_INTERNAL;
  }
}

// A rig map from a JSON path (preferred) or a built-in name; none when both are NULL.
meo_status rig_map_option(const char* rig, const char* rig_map_path, std::optional<meo::RigMap>* out);

inline meo_status null_argument(const char* function, const char* name) {
  set_error(std::string(function) + ": argument '" + name + "' must not be NULL");
  return MEO_ERROR_INVALID_ARGUMENT;
}

}  // namespace meo::capi
