#include "clips.hpp"

#include <cmath>
#include <stdexcept>

#include "manifest.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/resample.hpp"
#include "meo/core/rig/retarget.hpp"

namespace meo::test {

Clip load_clip(const std::string& name, const std::string& relative, double start, double end) {
  auto m = read_bvh_file(mocap_file(relative));
  if (!m.ok()) throw std::runtime_error(m.status().message());
  Motion motion = std::move(m).value();
  if (end > 0) {
    const int a = static_cast<int>(std::lround(start * motion.fps()));
    const int b = static_cast<int>(std::lround(end * motion.fps()));
    auto c = clip(motion, a, b - a + 1);
    if (!c.ok()) throw std::runtime_error(c.status().message());
    motion = std::move(c).value();
  }
  auto r = retarget_to_canonical(motion);
  if (!r.ok()) throw std::runtime_error(r.status().message());
  return Clip{name, std::move(r->motion), r->binding.body_height};
}

Clip kick_clip() {
  return load_clip("kick (cmu-daz/martial/03, 13.5-16.5 s, 120 fps)", "cmu-daz/martial/03.bvh", 13.5, 16.5);
}
Clip walk_clip() { return load_clip("walk (cmu-cc/002_01, 60 fps)", "cmu-cc/002_01.bvh", 0, 0); }
Clip jump_clip() { return load_clip("jump (cmu-cc/001_01, 2.4-5.0 s, 60 fps)", "cmu-cc/001_01.bvh", 2.4, 5.0); }
Clip dance_clip() { return load_clip("dance (cmu-cc/005_03, 0-3 s, 60 fps)", "cmu-cc/005_03.bvh", 0.0, 3.0); }

}  // namespace meo::test
