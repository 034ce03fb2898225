#include "meo/core/metrics/masked_gap.hpp"

#include <algorithm>
#include <string>

#include "meo/core/fk.hpp"
#include "meo/core/math/rotation.hpp"

namespace meo {

ConstraintSet MaskedGap::constraints() const { return build_constraints(source, keyed, {keyframe}, {}, options); }

Expected<MaskedGap> mask_gap(const Motion& truth, int key, int half) {
  const int a = key - half - 1, b = key + half + 1;
  if (half < 1 || a < 0 || b >= truth.frame_count()) {
    return InvalidArgument("mask_gap: a gap of " + std::to_string(half) + " frames each side of frame " +
                           std::to_string(key) + " does not fit in a clip of " + std::to_string(truth.frame_count()) +
                           " frames with a known frame at each end");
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

double gap_joint_error(const Motion& truth, const Motion& filled, const Window& window) {
  double sum = 0;
  int count = 0;
  WorldPose p, q;
  for (int f = window.first; f <= window.last; ++f) {
    compute_world_pose(truth, f, &p);
    compute_world_pose(filled, f, &q);
    for (size_t j = 0; j < p.positions.size(); ++j) {
      sum += (p.positions[j] - q.positions[j]).norm();
      ++count;
    }
  }
  return sum / std::max(1, count);
}

double gap_rotation_error(const Motion& truth, const Motion& filled, const Window& window) {
  double sum = 0;
  int count = 0;
  for (int f = window.first; f <= window.last; ++f) {
    for (int j = 1; j < truth.joint_count(); ++j) {
      sum += truth.rotation(f, j).angularDistance(filled.rotation(f, j));
      ++count;
    }
  }
  return sum / std::max(1, count);
}

}  // namespace meo
