#include "meo/diffusion/infiller_choice.hpp"

#include <atomic>

#include "meo/core/engine/spline_infiller.hpp"
#include "meo/core/log.hpp"

namespace meo::diffusion {
namespace {

// Warn once per process that the spline stands in for a missing model.
void warn_fallback(const std::string& why) {
  static std::atomic<bool> warned{false};
  if (!warned.exchange(true)) log(LogLevel::kWarning, "diffusion infill unavailable, using the spline infill: " + why);
}

// The module and the model in `dir`, then the infill on it.
Expected<std::shared_ptr<Infiller>> diffusion_infiller(const std::string& dir, int steps) {
  auto module = diffusion_module();
  if (!module.ok()) return module.status();
  auto model = (*module)->shared_model(dir);
  if (!model.ok()) return model.status();
  return (*module)->make_infiller(*model, steps);
}

// "auto": the diffusion model on first use, else the spline, saying why.
class AutoInfiller : public Infiller {
 public:
  AutoInfiller(std::string dir, int steps) : dir_(std::move(dir)), steps_(steps) {}
  const char* name() const override { return chosen_ ? chosen_->name() : "auto"; }
  std::string fallback_reason() const override { return fallback_; }
  Expected<Motion> infill(const ConstraintSet& c) override {
    if (!chosen_) {
      auto d = diffusion_infiller(dir_, steps_);
      if (d.ok()) {
        chosen_ = *d;
      } else {
        fallback_ = d.status().message();
        warn_fallback(fallback_);
        chosen_ = std::make_shared<SplineInfiller>();
      }
    }
    return chosen_->infill(c);
  }

 private:
  std::string dir_;
  int steps_;
  std::shared_ptr<Infiller> chosen_;
  std::string fallback_;
};

Status check_steps(int steps) {
  if (steps < 0 || steps > 1000) {
    return InvalidArgument("diffusion steps must be between 0 (the default) and 1000, got " + std::to_string(steps));
  }
  return Status::Ok();
}

Status check_kind(const std::string& kind) {
  if (kind != "auto" && kind != "diffusion" && kind != "spline") {
    return InvalidArgument("infiller must be auto, diffusion or spline, not \"" + kind + "\"");
  }
  return Status::Ok();
}

}  // namespace

Expected<std::shared_ptr<Infiller>> make_infiller(const std::string& kind, const std::string& model_dir, int steps) {
  if (Status s = check_steps(steps); !s.ok()) return s;
  if (Status s = check_kind(kind); !s.ok()) return s;
  if (kind == "spline") return std::shared_ptr<Infiller>(std::make_shared<SplineInfiller>());
  if (kind == "auto") return std::shared_ptr<Infiller>(std::make_shared<AutoInfiller>(model_dir, steps));
  auto d = diffusion_infiller(model_dir, steps);
  if (!d.ok()) return Status(d.status().code(), "infiller \"diffusion\": " + d.status().message());
  return d;
}

Expected<std::shared_ptr<Infiller>> make_model_infiller(const std::string& kind, ModelPtr model, int steps) {
  if (Status s = check_steps(steps); !s.ok()) return s;
  if (Status s = check_kind(kind); !s.ok()) return s;
  if (kind == "spline") return std::shared_ptr<Infiller>(std::make_shared<SplineInfiller>());
  auto module = diffusion_module();
  if (!module.ok()) return module.status();
  return (*module)->make_infiller(std::move(model), steps);
}

}  // namespace meo::diffusion
