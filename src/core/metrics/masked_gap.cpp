#include "meo/core/metrics/masked_gap.hpp"

#include <string>

#include "meo/core/math/rotation.hpp"

namespace meo {

ConstraintSet MaskedGap::constraints() const { return build_constraints(source, keyed, {keyframe}, {}, options); }

Expected<MaskedGap> mask_gap(const Motion& truth, int key, int half) {
  const int a = key - half - 1, b = key + half + 1;
  if (half < 1 || a < 0 || b >= truth.frame_count()) {
    return InvalidArgument("mask_gap: a gap of " + std::to_string(half) + " frames each side of frame " +
                           std::to_string(key) + " does not fit in a clip of " +
                           std::to_string(truth.frame_count()) + " frames with a known frame at each end");
  }
  MaskedGap m{truth, truth, key, {}};
  for (int f = a + 1; f < b; ++f) {
    const double t = static_cast<double>(f - a) / (b - a);
    for (int j = 0; j < truth.joint_count(); ++j)
      m.source.rotation(f, j) = slerp(truth.rotation(a, j), truth.rotation(b, j), t);
    m.source.set_root_translation(f, (1 - t) * truth.root_translation(a) + t * truth.root_translation(b));
  }
  m.keyed = m.source;
  for (int j = 0; j < truth.joint_count(); ++j) m.keyed.rotation(key, j) = truth.rotation(key, j);
  m.keyed.set_root_translation(key, truth.root_translation(key));
  m.options.window_seconds = half / truth.fps();
  return m;
}

}  // namespace meo
