// meo_motion_inbetween (include/meo/meo_inbetween.h; docs/ENGINE.md, "In-betweening").
#include "meo/core/engine/inbetween.hpp"

#include <string>
#include <vector>

#include "capi_internal.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "meo/diffusion/infiller_choice.hpp"

using meo::capi::guarded;
using meo::capi::null_argument;
using meo::capi::set_error;
using meo::capi::to_c;

extern "C" {

MEO_API meo_status meo_inbetween_options_init(meo_inbetween_options* opts, unsigned int version) {
  if (opts == nullptr) return null_argument("meo_inbetween_options_init", "opts");
  if (version != MEO_INBETWEEN_OPTIONS_VERSION) {
    set_error("meo_inbetween_options_init: unknown options version " + std::to_string(version));
    return MEO_ERROR_UNSUPPORTED;
  }
  *opts = meo_inbetween_options MEO_INBETWEEN_OPTIONS_INIT;
  return MEO_OK;
}

MEO_API meo_status meo_motion_inbetween(meo_motion** out, const meo_motion* motion, const meo_inbetween_options* opts) {
  return guarded("meo_motion_inbetween", [&]() -> meo_status {
    const char* fn = "meo_motion_inbetween";
    if (out == nullptr) return null_argument(fn, "out");
    *out = nullptr;
    if (motion == nullptr) return null_argument(fn, "motion");
    if (opts == nullptr) return null_argument(fn, "opts");
    if (opts->version != MEO_INBETWEEN_OPTIONS_VERSION) {
      set_error(std::string(fn) + ": options version " + std::to_string(opts->version) + " is not supported");
      return MEO_ERROR_UNSUPPORTED;
    }
    if (opts->key_count > 0 && opts->keys == nullptr) return null_argument(fn, "opts->keys");
    const meo::Motion& m = motion->motion;
    if (opts->key_count > static_cast<size_t>(m.frame_count())) {
      set_error(std::string(fn) + ": key_count " + std::to_string(opts->key_count) + " is more than the clip's " +
                std::to_string(m.frame_count()) + " frames");
      return MEO_ERROR_INVALID_ARGUMENT;
    }
    const std::vector<double> keys(opts->keys, opts->keys + (opts->keys ? opts->key_count : 0));
    auto gap = meo::resolve_gap(m.fps(), m.frame_count(), opts->from_seconds, opts->to_seconds, keys);
    if (!gap.ok()) return to_c(meo::Status(gap.status().code(), std::string(fn) + ": " + gap.status().message()));
    const std::string kind = opts->infiller ? opts->infiller : "auto";
    meo::capi::point_modules_at_library();
    auto infiller =
        opts->model != nullptr
            ? meo::diffusion::make_model_infiller(kind, opts->model->model, opts->diffusion_steps)
            : meo::diffusion::make_infiller(kind, opts->model_dir ? opts->model_dir : meo::capi::default_model_dir(),
                                            opts->diffusion_steps);
    if (!infiller.ok()) {
      return to_c(meo::Status(infiller.status().code(), std::string(fn) + ": " + infiller.status().message()));
    }
    // Canonical: made by meo_motion_retarget, or a saved canonical body (all 22 names in order).
    const bool canonical = motion->binding.has_value() || meo::canonical::is_canonical_skeleton(m.skeleton());
    if (canonical) {
      auto r = meo::inbetween_canonical(m, *gap, **infiller);
      if (!r.ok()) return to_c(meo::Status(r.status().code(), std::string(fn) + ": " + r.status().message()));
      *out = new meo_motion{std::move(r).value(), motion->binding};
      return MEO_OK;
    }
    meo::RetargetOptions ro;
    std::optional<meo::RigMap> map;
    if (meo_status st = meo::capi::rig_map_option(opts->rig, opts->rig_map_path, &map); st != MEO_OK) return st;
    if (map) ro.rig_map = &*map;
    auto c = meo::retarget_to_canonical(m, ro);
    if (!c.ok()) return to_c(c.status());
    auto r = meo::inbetween_source(m, c->motion, c->binding, *gap, **infiller);
    if (!r.ok()) return to_c(meo::Status(r.status().code(), std::string(fn) + ": " + r.status().message()));
    *out = new meo_motion{std::move(r).value(), std::nullopt};
    return MEO_OK;
  });
}

}  // extern "C"
