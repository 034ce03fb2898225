#include <cmath>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "capi_internal.hpp"
#include "meo/core/log.hpp"

namespace meo::capi {
namespace {
thread_local std::string g_last_error;
}

void set_error(const std::string& message) { g_last_error = message; }
void clear_error() { g_last_error.clear(); }
const char* last_error() { return g_last_error.c_str(); }

meo_status copy_string(char** out, const std::string& s, const char* function) {
  char* p = static_cast<char*>(std::malloc(s.size() + 1));
  if (p == nullptr) {
    set_error(std::string(function) + ": out of memory (" + std::to_string(s.size() + 1) + " bytes)");
    return MEO_ERROR_INTERNAL;
  }
  std::memcpy(p, s.data(), s.size());
  p[s.size()] = '\0';
  *out = p;
  return MEO_OK;
}

meo_status to_c(const Status& s) {
  if (s.ok()) return MEO_OK;
  set_error(s.message());
  switch (s.code()) {
    case StatusCode::kOk:
      return MEO_OK;
    case StatusCode::kInvalidArgument:
      return MEO_ERROR_INVALID_ARGUMENT;
    case StatusCode::kIoError:
      return MEO_ERROR_IO;
    case StatusCode::kParseError:
      return MEO_ERROR_PARSE;
    case StatusCode::kUnsupported:
      return MEO_ERROR_UNSUPPORTED;
    case StatusCode::kOutOfRange:
      return MEO_ERROR_OUT_OF_RANGE;
    case StatusCode::kRigError:
      return MEO_ERROR_RIG;
    case StatusCode::kCancelled:
      return MEO_ERROR_CANCELLED;
    case StatusCode::kQuestion:
      return MEO_QUESTION;
    case StatusCode::kInternal:
      return MEO_ERROR_INTERNAL;
  }
  return MEO_ERROR_INTERNAL;
}

}  // namespace meo::capi

extern "C" {

MEO_API const char* meo_version(void) { return MEO_VERSION_STRING; }

MEO_API int meo_version_number(void) { return MEO_VERSION_NUMBER; }

MEO_API void meo_string_free(char* s) { std::free(s); }

MEO_API const char* meo_last_error_message(void) { return meo::capi::last_error(); }

MEO_API const char* meo_status_name(meo_status status) {
  switch (status) {
    case MEO_OK:
      return "MEO_OK";
    case MEO_ERROR_INVALID_ARGUMENT:
      return "MEO_ERROR_INVALID_ARGUMENT";
    case MEO_ERROR_IO:
      return "MEO_ERROR_IO";
    case MEO_ERROR_PARSE:
      return "MEO_ERROR_PARSE";
    case MEO_ERROR_UNSUPPORTED:
      return "MEO_ERROR_UNSUPPORTED";
    case MEO_ERROR_OUT_OF_RANGE:
      return "MEO_ERROR_OUT_OF_RANGE";
    case MEO_ERROR_RIG:
      return "MEO_ERROR_RIG";
    case MEO_ERROR_CANCELLED:
      return "MEO_ERROR_CANCELLED";
    case MEO_QUESTION:
      return "MEO_QUESTION";
    case MEO_ERROR_INTERNAL:
      return "MEO_ERROR_INTERNAL";
  }
  return "MEO_ERROR_UNKNOWN";
}
}

namespace meo::capi {

meo_status rig_map_option(const char* rig, const char* rig_map_path, std::optional<meo::RigMap>* out) {
  out->reset();
  if (rig_map_path == nullptr && rig == nullptr) return MEO_OK;
  auto m = rig_map_path != nullptr ? meo::read_rig_map_json(rig_map_path) : meo::builtin_rig_map(rig);
  if (!m) return to_c(m.status());
  *out = std::move(m).value();
  return MEO_OK;
}

}  // namespace meo::capi

extern "C" MEO_API void meo_set_log_callback(meo_log_fn callback, void* user_data) {
  if (callback == nullptr) {
    meo::set_log_sink(nullptr);
    return;
  }
  meo::set_log_sink([callback, user_data](meo::LogLevel level, const std::string& message) {
    callback(static_cast<int>(level), message.c_str(), user_data);
  });
}
