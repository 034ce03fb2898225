#include "capi_internal.hpp"
#include "load_options.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/bvh/bvh_writer.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/io/motion_file.hpp"
#include "meo/core/rig/rig_map.hpp"

using meo::capi::guarded;
using meo::capi::null_argument;
using meo::capi::set_error;
using meo::capi::to_c;

extern "C" {

MEO_API meo_status meo_motion_load_options_init(meo_motion_load_options* opts, unsigned int version) {
  if (opts == nullptr) return null_argument("meo_motion_load_options_init", "opts");
  if (version != 1 && version != 2) {
    set_error("meo_motion_load_options_init: unknown options version " + std::to_string(version) +
              " (this library knows versions 1 and 2)");
    return MEO_ERROR_UNSUPPORTED;
  }
  // Only the fields `version` has: a version 1 caller's struct ends after unit_scale.
  opts->version = version;
  opts->fps_override = 0.0;
  opts->unit_scale = 0.0;
  if (version >= 2) {
    opts->animation = nullptr;
    opts->skin = nullptr;
    opts->sample_fps = 0.0;
  }
  return MEO_OK;
}

MEO_API meo_status meo_motion_load(meo_motion** out, const char* path, const meo_motion_load_options* opts) {
  static const char* kFn = "meo_motion_load";
  return guarded(kFn, [&]() -> meo_status {
    if (out == nullptr) return null_argument(kFn, "out");
    *out = nullptr;
    if (path == nullptr) return null_argument(kFn, "path");
    meo::MotionReadOptions o;
    if (meo_status st = meo::capi::read_load_options(kFn, opts, &o); st != MEO_OK) return st;
    // The format follows the extension (include/meo/core/io/motion_file.hpp).
    auto format = meo::motion_format_for_path(path, false);
    if (!format) return to_c(format.status());
    if (meo_status st = meo::capi::check_load_options(kFn, *format, o, path); st != MEO_OK) return st;
    auto m = meo::read_motion_file(path, o);
    if (!m) return to_c(m.status());
    *out = new meo_motion{std::move(m).value(), std::nullopt};
    return MEO_OK;
  });
}

MEO_API meo_status meo_motion_save(const meo_motion* motion, const char* path) {
  return guarded("meo_motion_save", [&]() -> meo_status {
    if (motion == nullptr) return null_argument("meo_motion_save", "motion");
    if (path == nullptr) return null_argument("meo_motion_save", "path");
    return to_c(meo::write_motion_file(motion->motion, path));
  });
}

MEO_API void meo_motion_free(meo_motion* motion) { delete motion; }

MEO_API int32_t meo_motion_frame_count(const meo_motion* motion) {
  return motion == nullptr ? 0 : motion->motion.frame_count();
}

MEO_API double meo_motion_fps(const meo_motion* motion) { return motion == nullptr ? 0.0 : motion->motion.fps(); }

MEO_API int32_t meo_motion_joint_count(const meo_motion* motion) {
  return motion == nullptr ? 0 : motion->motion.joint_count();
}

MEO_API const char* meo_motion_joint_name(const meo_motion* motion, int32_t index) {
  if (motion == nullptr || index < 0 || index >= motion->motion.joint_count()) return nullptr;
  return motion->motion.skeleton().joint(index).name.c_str();
}

MEO_API int32_t meo_motion_joint_parent(const meo_motion* motion, int32_t index) {
  if (motion == nullptr || index < 0 || index >= motion->motion.joint_count()) return -2;
  return motion->motion.skeleton().parent(index);
}

MEO_API meo_status meo_motion_joint_positions(double* out, size_t out_len, const meo_motion* motion,
                                              int32_t first_frame, int32_t frame_count) {
  return guarded("meo_motion_joint_positions", [&]() -> meo_status {
    if (out == nullptr) return null_argument("meo_motion_joint_positions", "out");
    if (motion == nullptr) return null_argument("meo_motion_joint_positions", "motion");
    const meo::Motion& m = motion->motion;
    if (first_frame < 0 || frame_count < 0 || first_frame + static_cast<int64_t>(frame_count) > m.frame_count()) {
      set_error("meo_motion_joint_positions: frames [" + std::to_string(first_frame) + ", " +
                std::to_string(static_cast<int64_t>(first_frame) + frame_count) + ") are outside the motion's " +
                std::to_string(m.frame_count()) + " frames");
      return MEO_ERROR_OUT_OF_RANGE;
    }
    const size_t need = static_cast<size_t>(frame_count) * static_cast<size_t>(m.joint_count()) * 3;
    if (out_len < need) {
      set_error("meo_motion_joint_positions: buffer holds " + std::to_string(out_len) + " doubles, " +
                std::to_string(need) + " needed");
      return MEO_ERROR_OUT_OF_RANGE;
    }
    const auto pos = meo::compute_world_positions(m, first_frame, frame_count);
    for (size_t i = 0; i < pos.size(); ++i) {
      out[i * 3 + 0] = pos[i].x();
      out[i * 3 + 1] = pos[i].y();
      out[i * 3 + 2] = pos[i].z();
    }
    return MEO_OK;
  });
}

MEO_API meo_status meo_retarget_options_init(meo_retarget_options* opts, unsigned int version) {
  if (opts == nullptr) return null_argument("meo_retarget_options_init", "opts");
  if (version != MEO_RETARGET_OPTIONS_VERSION) {
    set_error("meo_retarget_options_init: unknown options version " + std::to_string(version));
    return MEO_ERROR_UNSUPPORTED;
  }
  *opts = meo_retarget_options MEO_RETARGET_OPTIONS_INIT;
  return MEO_OK;
}

MEO_API meo_status meo_motion_retarget(meo_motion** out, const meo_motion* source, const meo_retarget_options* opts) {
  return guarded("meo_motion_retarget", [&]() -> meo_status {
    if (out == nullptr) return null_argument("meo_motion_retarget", "out");
    *out = nullptr;
    if (source == nullptr) return null_argument("meo_motion_retarget", "source");
    meo::RetargetOptions o;
    std::optional<meo::RigMap> map;
    if (opts != nullptr) {
      if (opts->version != MEO_RETARGET_OPTIONS_VERSION) {
        set_error("meo_motion_retarget: options version " + std::to_string(opts->version) + " is not supported");
        return MEO_ERROR_UNSUPPORTED;
      }
      o.ground = opts->ground != 0;
      if (meo_status st = meo::capi::rig_map_option(opts->rig, opts->rig_map_path, &map); st != MEO_OK) return st;
    }
    if (map) o.rig_map = &*map;
    auto r = meo::retarget_to_canonical(source->motion, o);
    if (!r) return to_c(r.status());
    *out = new meo_motion{std::move(r->motion), std::move(r->binding)};
    return MEO_OK;
  });
}

MEO_API const char* meo_motion_rig_name(const meo_motion* motion) {
  if (motion == nullptr || !motion->binding) return "";
  return motion->binding->map.name.c_str();
}
}
