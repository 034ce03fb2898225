// The infill an engine user asks for, by name; the one place that knows which infills exist. The
// diffusion infill comes from the module libmeo_diffusion.so, loaded on first use
// (meo/diffusion/diffusion_module.hpp), so this code, the C ABI and the CLI never link libtorch.
#pragma once

#include <memory>
#include <string>

#include "meo/core/engine/constraints.hpp"
#include "meo/core/status.hpp"
#include "meo/diffusion/diffusion_module.hpp"

namespace meo::diffusion {

// "auto": the spline infill, meo's default since the in-betweening bench measured the learned
// infill level with it (docs/BENCHMARKS.md, "In-betweening"; the model is not loaded);
// "diffusion": the module and the model must load (their error is returned: kUnsupported for a
// missing module); "spline". `model_dir` empty: the module's default_model_dir(). `steps`: DDIM
// steps per model, 0 for the default, at most 1000.
Expected<std::shared_ptr<Infiller>> make_infiller(const std::string& kind, const std::string& model_dir = "",
                                                  int steps = 0);

// The same with a model already loaded (a meo_model): "diffusion" uses it, "auto" and "spline"
// ignore it.
Expected<std::shared_ptr<Infiller>> make_model_infiller(const std::string& kind, ModelPtr model, int steps = 0);

}  // namespace meo::diffusion
