// `meo train --role inbetween`: trains the residual in-betweener (docs/DIFFUSION.md, "Residual
// in-betweener") on a dataset from `meo dataset`; tools/train_inbetween.cpp.
#pragma once

#include "cli_common.hpp"

namespace meo::cli {

// Writes OUT/inbetween.pt, OUT/inbetween.best.pt and OUT/inbetween.json, resuming from them.
int train_inbetween(const Args& args);

}  // namespace meo::cli
