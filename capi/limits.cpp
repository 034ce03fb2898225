// C shim of meo/core/limits.hpp (include/meo/meo_limits.h).
#include "meo/core/limits.hpp"

#include "capi_internal.hpp"
#include "meo/meo_limits.h"

using meo::capi::guarded;
using meo::capi::null_argument;
using meo::capi::to_c;

extern "C" {

MEO_API meo_status meo_limit_get(double* out, const char* name) {
  return guarded("meo_limit_get", [&]() -> meo_status {
    if (!out) return null_argument("meo_limit_get", "out");
    if (!name) return null_argument("meo_limit_get", "name");
    auto v = meo::get_limit(name);
    if (!v.ok()) return to_c(meo::Status(v.status().code(), "meo_limit_get: " + v.status().message()));
    *out = *v;
    return MEO_OK;
  });
}

MEO_API meo_status meo_limit_set(const char* name, double value) {
  return guarded("meo_limit_set", [&]() -> meo_status {
    if (!name) return null_argument("meo_limit_set", "name");
    meo::Status s = meo::set_limit(name, value);
    if (!s.ok()) return to_c(meo::Status(s.code(), "meo_limit_set: " + s.message()));
    return MEO_OK;
  });
}

}  // extern "C"
