// The infill an engine user asks for, by name; the one place that knows which infills this build
// has. Built with or without libtorch (the C ABI and the CLI both use it).
#pragma once

#include <memory>
#include <string>

#include "meo/core/engine/constraints.hpp"
#include "meo/core/status.hpp"

namespace meo::diffusion {

// "auto": the diffusion model when one loads, at the first edit, else the spline with one logged
// warning per process; "diffusion": the model must load (its error is returned; kUnsupported in a
// build without libtorch); "spline". `model_dir` empty: default_model_dir(). `steps`: DDIM steps per
// model, 0 for the default, at most 1000.
Expected<std::shared_ptr<Infiller>> make_infiller(const std::string& kind, const std::string& model_dir = "",
                                                  int steps = 0);

}  // namespace meo::diffusion
