// The residual in-betweener as an Infiller (docs/DIFFUSION.md, "Residual in-betweener";
// docs/ENGINE.md, "In-betweening"). For a gap (a constraint set whose motion is unknown, as
// `meo inbetween` builds it) the spline solution is computed, resampled to the model's 20 fps, and
// each window's gap gets one chunk with up to 1 s of known motion on each side, canonicalised and
// normalised like the training windows; the network adds its residual on the unknown samples, and
// the difference from the spline is laid back over the spline at the clip's rate
// (meo/diffusion/overlay.hpp). Known frames stay the spline's, bit for bit. An edit (motion known
// under the windows) is the spline's: the model was trained on gaps only.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "meo/core/engine/constraints.hpp"
#include "meo/diffusion/residual_inbetweener.hpp"

namespace meo::diffusion {

struct ResidualModel {
  std::unique_ptr<ResidualInbetweener> net;
  std::vector<float> mean, std;  // the training set's feature normalisation
  double fps = 20;
  int frames = 80;  // the training windows' length; a chunk is at most this long
  int steps = 0;    // training steps of these weights
  std::string dir;
};

// DIR/inbetween.json (format "meo-inbetweener" version 1) and DIR/inbetween.pt. Errors name the
// file: missing or damaged (kIoError), another version (kUnsupported), another shape (kInvalidArgument).
Expected<std::shared_ptr<const ResidualModel>> load_residual_model(const std::string& dir);

// `dir` when given, else the first of model_dir_candidates("") holding inbetween.json; loaded
// once per folder per process.
Expected<std::shared_ptr<const ResidualModel>> shared_residual_model(const std::string& dir);

class ResidualInfiller : public Infiller {
 public:
  explicit ResidualInfiller(std::shared_ptr<const ResidualModel> model);
  const char* name() const override { return "residual"; }
  Expected<Motion> infill(const ConstraintSet& constraints) override;

 private:
  Expected<Motion> infill_gaps(const ConstraintSet& constraints);
  // The network on `stretch`, the spline solution around the windows, with `constraints` on it.
  Expected<Motion> infill_stretch(const ConstraintSet& constraints, const Motion& stretch);
  std::shared_ptr<const ResidualModel> model_;
};

}  // namespace meo::diffusion
