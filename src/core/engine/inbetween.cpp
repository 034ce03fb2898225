// In-betweening (docs/ENGINE.md, "In-betweening").
#include "meo/core/engine/inbetween.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "meo/core/math/rotation.hpp"
#include "meo/core/resample.hpp"

namespace meo {
namespace {

std::string secs(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

// Anchors of the gap in order: from, the keys, to.
std::vector<int> anchors_of(const GapFrames& gap) {
  std::vector<int> a{gap.from};
  a.insert(a.end(), gap.keys.begin(), gap.keys.end());
  a.push_back(gap.to);
  return a;
}

Status check_gap(const Motion& m, const GapFrames& gap) {
  if (gap.from < 0 || gap.to >= m.frame_count() || gap.to - gap.from < 2) {
    return InvalidArgument("inbetween: the gap (frames " + std::to_string(gap.from) + ", " + std::to_string(gap.to) +
                           ") must hold a frame strictly inside a clip of " + std::to_string(m.frame_count()) +
                           " frames");
  }
  for (int k : gap.keys) {
    if (k <= gap.from || k >= gap.to) {
      return InvalidArgument("inbetween: key frame " + std::to_string(k) + " is outside the gap");
    }
  }
  if (!std::is_sorted(gap.keys.begin(), gap.keys.end()) ||
      std::adjacent_find(gap.keys.begin(), gap.keys.end()) != gap.keys.end()) {
    return InvalidArgument("inbetween: keys must be sorted and unique");
  }
  return Status::Ok();
}

// Copies frame f of `from` into frame g of `to` (every joint's rotation and translation).
void copy_frame(const Motion& from, int f, Motion* to, int g) {
  for (int j = 0; j < from.joint_count(); ++j) {
    to->rotation(g, j) = from.rotation(f, j);
    if (from.skeleton().joint(j).has_translation()) to->set_translation(g, j, from.translation(f, j));
  }
}
void copy_frame(const Motion& from, int f, Motion* to) { copy_frame(from, f, to, f); }

// Frames outside (from, to) and the keys back from `original`, bit for bit.
void restore_known(const Motion& original, const GapFrames& gap, Motion* out) {
  for (int f = 0; f < original.frame_count(); ++f) {
    if (f <= gap.from || f >= gap.to || std::binary_search(gap.keys.begin(), gap.keys.end(), f)) {
      copy_frame(original, f, out);
    }
  }
}

}  // namespace

Expected<GapFrames> resolve_gap(double fps, int frames, double from_s, double to_s, const std::vector<double>& key_s) {
  if (!(fps > 0) || frames < 1) return InvalidArgument("inbetween: the clip has no frames");
  const double end = (frames - 1) / fps;
  const std::string range = "the clip runs from 0 to " + secs(end) + " (" + std::to_string(frames) + " frames at " +
                            secs(fps).substr(0, secs(fps).size() - 2) + " fps)";
  if (!std::isfinite(from_s)) return InvalidArgument("inbetween: --from must be a finite number of seconds");
  if (!std::isfinite(to_s)) return InvalidArgument("inbetween: --to must be a finite number of seconds");
  if (from_s >= to_s) {
    return InvalidArgument("inbetween: --from (" + secs(from_s) + ") must be before --to (" + secs(to_s) + ")");
  }
  if (from_s < 0 || std::lround(from_s * fps) > frames - 1) {
    return InvalidArgument("inbetween: --from " + secs(from_s) + " is outside the clip; " + range);
  }
  if (std::lround(to_s * fps) > frames - 1) {
    return InvalidArgument("inbetween: --to " + secs(to_s) + " is past the clip's end; " + range);
  }
  GapFrames g;
  g.from = static_cast<int>(std::lround(from_s * fps));
  g.to = static_cast<int>(std::lround(to_s * fps));
  if (g.to - g.from < 2) {
    return InvalidArgument("inbetween: no frame lies strictly between --from " + secs(from_s) + " (frame " +
                           std::to_string(g.from) + ") and --to " + secs(to_s) + " (frame " + std::to_string(g.to) +
                           ")");
  }
  for (double k : key_s) {
    const long f = std::isfinite(k) ? std::lround(k * fps) : -1;
    if (!std::isfinite(k) || f <= g.from || f >= g.to) {
      return InvalidArgument("inbetween: --key " + (std::isfinite(k) ? secs(k) : std::string("(not finite)")) +
                             " is outside the gap: keys must lie strictly between --from " + secs(from_s) +
                             " and --to " + secs(to_s) + " (frames " + std::to_string(g.from + 1) + " to " +
                             std::to_string(g.to - 1) + ")");
    }
    g.keys.push_back(static_cast<int>(f));
  }
  std::sort(g.keys.begin(), g.keys.end());
  g.keys.erase(std::unique(g.keys.begin(), g.keys.end()), g.keys.end());
  return g;
}

ConstraintSet InbetweenGap::constraints() const {
  ConstraintSet c;
  c.source = &base;
  c.keyed = &keyed;
  c.keyframes = anchors_of(gap);
  Window w;
  w.first = gap.from;
  w.last = gap.to;
  c.windows.push_back(w);
  c.motion_unknown = true;
  return c;
}

Expected<InbetweenGap> make_inbetween_gap(const Motion& motion, const GapFrames& gap) {
  if (Status s = check_gap(motion, gap); !s.ok()) return s;
  InbetweenGap g{motion, motion, gap};
  const int a = gap.from, b = gap.to;
  for (int f = a + 1; f < b; ++f) {
    const double t = static_cast<double>(f - a) / (b - a);
    for (int j = 0; j < motion.joint_count(); ++j)
      g.base.rotation(f, j) = slerp(motion.rotation(a, j), motion.rotation(b, j), t);
    g.base.set_root_translation(f, (1 - t) * motion.root_translation(a) + t * motion.root_translation(b));
  }
  g.keyed = g.base;
  for (int k : gap.keys) copy_frame(motion, k, &g.keyed);
  return g;
}

Expected<Motion> inbetween_canonical(const Motion& motion, const GapFrames& gap, Infiller& infiller) {
  auto g = make_inbetween_gap(motion, gap);
  if (!g.ok()) return g.status();
  auto filled = infiller.infill(g->constraints());
  if (!filled.ok()) return filled.status();
  if (filled->frame_count() != motion.frame_count() || filled->joint_count() != motion.joint_count()) {
    return Status(StatusCode::kInternal,
                  std::string("inbetween: the ") + infiller.name() + " infill returned a motion of another shape");
  }
  Motion out = std::move(filled).value();
  restore_known(motion, gap, &out);
  return out;
}

Expected<Motion> inbetween_source(const Motion& source, const Motion& canonical, const RigBinding& binding,
                                  const GapFrames& gap, Infiller& infiller, Motion* canonical_out) {
  if (source.frame_count() != canonical.frame_count()) {
    return InvalidArgument("inbetween: the canonical motion and the source differ in frame count");
  }
  if (Status s = check_gap(source, gap); !s.ok()) return s;
  auto filled = inbetween_canonical(canonical, gap, infiller);
  if (!filled.ok()) return filled.status();
  // Source joints that are not mapped and have no mapped joint below them: slerped between the
  // anchors (the old motion under the gap is what the user replaces). Unmapped joints between mapped
  // ones (twist bones, an extra spine joint) keep their local animation, as in edits: the transfer
  // sets the mapped joints' world rotations whatever their parents do.
  const Skeleton& sk = source.skeleton();
  const int n = sk.joint_count();
  std::vector<char> mapped_below(static_cast<size_t>(n), 0);
  for (int j = 0; j < canonical::kJointCount; ++j) {
    const int s = binding.map.source_joint[static_cast<size_t>(j)];
    if (s >= 0) mapped_below[static_cast<size_t>(s)] = 1;
  }
  for (int s = n - 1; s > 0; --s) {  // parents precede children
    const int p = sk.parent(s);
    if (p >= 0 && mapped_below[static_cast<size_t>(s)]) mapped_below[static_cast<size_t>(p)] = 1;
  }
  Motion prepared = source;
  const std::vector<int> anchors = anchors_of(gap);
  for (size_t i = 0; i + 1 < anchors.size(); ++i) {
    const int a = anchors[i], b = anchors[i + 1];
    for (int f = a + 1; f < b; ++f) {
      const double t = static_cast<double>(f - a) / (b - a);
      for (int s = 0; s < n; ++s) {
        if (mapped_below[static_cast<size_t>(s)] || sk.joint(s).end_site) continue;
        prepared.rotation(f, s) = slerp(source.rotation(a, s), source.rotation(b, s), t);
      }
    }
  }
  // Only the gap's frames change, so only they are transferred (the cost follows the gap, not the clip).
  const int count = gap.to - gap.from + 1;
  auto ps = clip(prepared, gap.from, count), oc = clip(canonical, gap.from, count), fc = clip(*filled, gap.from, count);
  if (!ps.ok() || !oc.ok() || !fc.ok()) return InvalidArgument("inbetween: the gap does not fit the clip");
  auto part = transfer_to_source(*ps, binding, *oc, *fc);
  if (!part.ok()) return part.status();
  Expected<Motion> out = source;
  for (int f = gap.from + 1; f < gap.to; ++f) copy_frame(*part, f - gap.from, &*out, f);
  restore_known(source, gap, &*out);
  if (canonical_out) *canonical_out = std::move(filled).value();
  return out;
}

Motion hold_last_frame(const Motion& motion, const GapFrames& gap) {
  Motion out = motion;
  int last = gap.from;
  for (int f = gap.from + 1; f < gap.to; ++f) {
    if (std::binary_search(gap.keys.begin(), gap.keys.end(), f)) {
      last = f;
      continue;
    }
    copy_frame(motion, last, &out, f);
  }
  return out;
}

Motion straight_interpolation(const Motion& motion, const GapFrames& gap) {
  Motion out = motion;
  const std::vector<int> anchors = anchors_of(gap);
  for (size_t i = 0; i + 1 < anchors.size(); ++i) {
    const int a = anchors[i], b = anchors[i + 1];
    for (int f = a + 1; f < b; ++f) {
      const double t = static_cast<double>(f - a) / (b - a);
      for (int j = 0; j < motion.joint_count(); ++j)
        out.rotation(f, j) = slerp(motion.rotation(a, j), motion.rotation(b, j), t);
      out.set_root_translation(f, (1 - t) * motion.root_translation(a) + t * motion.root_translation(b));
    }
  }
  return out;
}

}  // namespace meo
