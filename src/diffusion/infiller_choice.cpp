#include "meo/diffusion/infiller_choice.hpp"

#include "meo/core/engine/spline_infiller.hpp"

namespace meo::diffusion {
namespace {

// The module and the model in `dir`, then the infill on it.
Expected<std::shared_ptr<Infiller>> diffusion_infiller(const std::string& dir, int steps) {
  auto module = diffusion_module();
  if (!module.ok()) return module.status();
  auto model = (*module)->shared_model(dir);
  if (!model.ok()) return model.status();
  return (*module)->make_infiller(*model, steps);
}

// The residual in-betweener (docs/DIFFUSION.md, "Residual in-betweener") from the module.
Expected<std::shared_ptr<Infiller>> residual_infiller(const std::string& dir) {
  auto module = diffusion_module();
  if (!module.ok()) return Status(module.status().code(), "infiller \"residual\": " + module.status().message());
  auto r = (*module)->make_residual_infiller(dir);
  if (!r.ok()) return Status(r.status().code(), "infiller \"residual\": " + r.status().message());
  return r;
}

Status check_steps(int steps) {
  if (steps < 0 || steps > 1000) {
    return InvalidArgument("diffusion steps must be between 0 (the default) and 1000, got " + std::to_string(steps));
  }
  return Status::Ok();
}

Status check_kind(const std::string& kind) {
  if (kind != "auto" && kind != "diffusion" && kind != "spline" && kind != "residual") {
    return InvalidArgument("infiller must be auto, diffusion or spline, or residual (the in-betweener), not \"" + kind +
                           "\"");
  }
  return Status::Ok();
}

}  // namespace

Expected<std::shared_ptr<Infiller>> make_infiller(const std::string& kind, const std::string& model_dir, int steps) {
  if (Status s = check_steps(steps); !s.ok()) return s;
  if (Status s = check_kind(kind); !s.ok()) return s;
  // "auto" is the spline: on gaps with the truth known the learned infill is level with it, not
  // ahead (docs/BENCHMARKS.md, "In-betweening"), so meo does not load libtorch unasked.
  if (kind == "spline" || kind == "auto") return std::shared_ptr<Infiller>(std::make_shared<SplineInfiller>());
  if (kind == "residual") return residual_infiller(model_dir);
  auto d = diffusion_infiller(model_dir, steps);
  if (!d.ok()) return Status(d.status().code(), "infiller \"diffusion\": " + d.status().message());
  return d;
}

Expected<std::shared_ptr<Infiller>> make_model_infiller(const std::string& kind, ModelPtr model, int steps) {
  if (Status s = check_steps(steps); !s.ok()) return s;
  if (Status s = check_kind(kind); !s.ok()) return s;
  if (kind == "spline" || kind == "auto") return std::shared_ptr<Infiller>(std::make_shared<SplineInfiller>());
  if (kind == "residual") return residual_infiller("");
  auto module = diffusion_module();
  if (!module.ok()) return module.status();
  return (*module)->make_infiller(std::move(model), steps);
}

}  // namespace meo::diffusion
