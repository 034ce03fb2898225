// Real clips from ../shared/data/mocap on the canonical body, for engine tests.
#pragma once

#include <string>

#include "meo/core/motion.hpp"

namespace meo::test {

struct Clip {
  std::string name;
  Motion canonical;
  double body_height = 0;
};

// `relative` inside the mocap folder, trimmed to [start, end] seconds (end <= 0: the whole file).
Clip load_clip(const std::string& name, const std::string& relative, double start, double end);

// The four clips the engine is tested on: a kick, a walk, a jump and a dance.
Clip kick_clip();
Clip walk_clip();
Clip jump_clip();
Clip dance_clip();

}  // namespace meo::test
