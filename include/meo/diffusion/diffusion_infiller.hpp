// The diffusion infill (docs/DIFFUSION.md, "How an edit is infilled"): the engine's second Infiller. The spline
// solution is computed first; the edited stretch is resampled to the models' 20 fps and cut into 3 s chunks
// around each window; in each chunk the root model samples the root trajectory (only where the edit
// moved the root: an arm edit keeps the source's root), then the body model samples the body with
// that root known, both by DDIM guided toward the spline solution, with every
// known frame (outside the windows, keyframes, preserved frames) imputed. The difference from the
// spline at 20 fps is then laid back over the spline solution at the clip's frame rate, so known
// frames stay exact and the seams stay smooth.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "meo/core/engine/constraints.hpp"
#include "meo/diffusion/denoiser.hpp"

namespace meo::diffusion {

// A trained pair: DIR/root.pt + root.json, DIR/body.pt + body.json (from `meo train`).
struct DiffusionModel {
  std::unique_ptr<Denoiser> root, body;
  std::vector<float> mean, std;  // feature normalisation (the training set's)
  double fps = 20;
  int frames = 60;
  std::string dir;
  int root_steps = 0, body_steps = 0;  // training steps, from the sidecars
  // The body model was trained with limb masks (body.json "limb_share" > 0): the infill then keeps
  // the limbs an edit leaves alone known. A model trained without them is not given such masks.
  bool limb_masks = false;
};

// Loads a model pair, checking each sidecar's format, version, role and layout against the weights;
// every sidecar field is validated (meo/diffusion/sidecar.hpp) before a tensor is built, and no
// exception leaves it.
// Errors name the file: missing, damaged or truncated (kIoError), another format version
// (kUnsupported), another shape or role (kInvalidArgument), an unreadable sidecar (kParseError).
Expected<std::shared_ptr<const DiffusionModel>> load_model(const std::string& dir);

// Where the engine looks for a model without configuration, in order (docs/INSTALL.md, "Installing the build"):
// $MEO_MODEL_DIR when set; <library_dir>/../share/meo/models, the model shipped with the
// installation whose library directory is `library_dir` (the folder of libmeo.so, found by the C
// ABI from the library's own location, so a moved install still finds it; empty: skipped; the
// "../share" is the configured relative path from the libdir to the datadir); the configured
// install prefix's share/meo/models; the source tree's models/.
std::vector<std::string> model_dir_candidates(const std::string& library_dir);

// $MEO_MODEL_DIR when set (even without a model there: loading it then fails naming it), else the
// first of model_dir_candidates(library_dir) that holds root.json; empty when none does
// (shared_model("") then fails naming every place it looked).
std::string default_model_dir(const std::string& library_dir = "");

// The library directory shared_model("") passes to default_model_dir: set_library_dir's, else the
// folder of libmeo.so, which holds the core (meo/core/module_loader.hpp) and which the modules and the CLI
// share, so an install found from a moved prefix finds its own share/meo/models.
void set_library_dir(const std::string& dir);
std::string library_dir_for_models();

// load_model, once per directory per process; later calls return the same model or the same error.
// `dir` empty: default_model_dir(library_dir_for_models()); when no candidate holds a model the
// kIoError lists every place looked at.
Expected<std::shared_ptr<const DiffusionModel>> shared_model(const std::string& dir);

struct DiffusionOptions {
  int steps = 10;             // DDIM steps per model (the sweep in docs/BENCHMARKS.md chose it)
  double guide_weight = 1.0;  // lambda(t) = guide_weight * t / T toward the spline solution
  int seed = 1;
  bool two_stage = true;         // false: the body model alone, on the spline solution's root
  double context_seconds = 0.5;  // known motion kept on each side of a window inside its chunk
};

class DiffusionInfiller : public Infiller {
 public:
  DiffusionInfiller(std::shared_ptr<const DiffusionModel> model, DiffusionOptions options = {});
  const char* name() const override { return options_.two_stage ? "diffusion" : "diffusion-single-stage"; }
  Expected<Motion> infill(const ConstraintSet& constraints) override;

 private:
  Expected<Motion> infill_unguarded(const ConstraintSet& constraints);
  std::shared_ptr<const DiffusionModel> model_;
  DiffusionOptions options_;
};

}  // namespace meo::diffusion
