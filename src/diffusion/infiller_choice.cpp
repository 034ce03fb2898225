#include "meo/diffusion/infiller_choice.hpp"

#include <atomic>

#include "meo/core/engine/spline_infiller.hpp"
#include "meo/core/log.hpp"
#ifdef MEO_HAVE_TORCH
#include "meo/diffusion/diffusion_infiller.hpp"
#endif

namespace meo::diffusion {
namespace {

#ifdef MEO_HAVE_TORCH
// Warn once per process that the spline stands in for a missing model.
void warn_fallback(const std::string& why) {
  static std::atomic<bool> warned{false};
  if (!warned.exchange(true)) log(LogLevel::kWarning, "diffusion infill unavailable, using the spline infill: " + why);
}

// "auto": the diffusion model on first use, else the spline.
class AutoInfiller : public Infiller {
 public:
  AutoInfiller(std::string dir, DiffusionOptions o) : dir_(std::move(dir)), options_(o) {}
  const char* name() const override { return chosen_ ? chosen_->name() : "auto"; }
  Expected<Motion> infill(const ConstraintSet& c) override {
    if (!chosen_) {
      auto m = shared_model(dir_);
      if (m.ok()) {
        chosen_ = std::make_unique<DiffusionInfiller>(*m, options_);
      } else {
        warn_fallback(m.status().message());
        chosen_ = std::make_unique<SplineInfiller>();
      }
    }
    return chosen_->infill(c);
  }

 private:
  std::string dir_;
  DiffusionOptions options_;
  std::unique_ptr<Infiller> chosen_;
};
#endif

}  // namespace

Expected<std::shared_ptr<Infiller>> make_infiller(const std::string& kind, const std::string& model_dir, int steps) {
  if (steps < 0 || steps > 1000) {
    return InvalidArgument("diffusion steps must be between 0 (the default) and 1000, got " + std::to_string(steps));
  }
  if (kind == "spline") return std::shared_ptr<Infiller>(std::make_shared<SplineInfiller>());
  if (kind != "auto" && kind != "diffusion") {
    return InvalidArgument("infiller must be auto, diffusion or spline, not \"" + kind + "\"");
  }
#ifdef MEO_HAVE_TORCH
  DiffusionOptions options;
  if (steps > 0) options.steps = steps;
  if (kind == "auto") return std::shared_ptr<Infiller>(std::make_shared<AutoInfiller>(model_dir, options));
  auto m = shared_model(model_dir);
  if (!m.ok()) return m.status();
  return std::shared_ptr<Infiller>(std::make_shared<DiffusionInfiller>(*m, options));
#else
  (void)model_dir;
  if (kind == "auto") return std::shared_ptr<Infiller>(std::make_shared<SplineInfiller>());
  return Unsupported("infiller \"diffusion\": this meo was built without libtorch (the spline infill only)");
#endif
}

}  // namespace meo::diffusion
