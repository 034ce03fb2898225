#include "meo/core/rig/retarget.hpp"

#include <algorithm>
#include <cmath>

#include "meo/core/fk.hpp"

namespace meo {
namespace {

using namespace canonical;

Skeleton make_canonical_skeleton() {
  Skeleton sk;
  for (int j = 0; j < kJointCount; ++j) {
    Joint joint;
    joint.name = kNames[static_cast<size_t>(j)];
    joint.parent = kParents[static_cast<size_t>(j)];
    if (j == 0) joint.channels = {Channel::kXpos, Channel::kYpos, Channel::kZpos};
    joint.channels.insert(joint.channels.end(), {Channel::kZrot, Channel::kYrot, Channel::kXrot});
    sk.add_joint(joint);
  }
  return sk;
}

// Children of each canonical joint, computed once (used per joint per frame).
const std::vector<int>& children_of(int j) {
  static const auto kChildren = [] {
    std::array<std::vector<int>, kJointCount> table;
    for (int c = 1; c < kJointCount; ++c) table[static_cast<size_t>(kParents[static_cast<size_t>(c)])].push_back(c);
    return table;
  }();
  return kChildren[static_cast<size_t>(j)];
}

// Source-side target positions of every canonical joint that has one.
void compute_targets(const RigBinding& b, const std::vector<Vec3>& src_pos, std::array<Vec3, kJointCount>* t,
                     std::array<bool, kJointCount>* has) {
  for (int j = 0; j < kJointCount; ++j) {
    const int s = b.map.source_joint[static_cast<size_t>(j)];
    (*has)[static_cast<size_t>(j)] = true;
    if (s >= 0) {
      (*t)[static_cast<size_t>(j)] = src_pos[static_cast<size_t>(s)];
    } else if (b.interp_a[static_cast<size_t>(j)] >= 0) {
      const double u = b.interp_t[static_cast<size_t>(j)];
      (*t)[static_cast<size_t>(j)] = (1 - u) * src_pos[static_cast<size_t>(b.interp_a[static_cast<size_t>(j)])] +
                                     u * src_pos[static_cast<size_t>(b.interp_b[static_cast<size_t>(j)])];
    } else {
      (*has)[static_cast<size_t>(j)] = false;
    }
  }
}

// Canonical world rotation of joint j that aims its children at their targets, starting from
// `predicted`. `origin` is j's canonical world position.
Quat aim(int j, const Quat& predicted, const Vec3& origin, const Skeleton& canon,
         const std::array<Vec3, kJointCount>& target, const std::array<bool, kJointCount>& has) {
  std::vector<Vec3> from, to;
  std::vector<double> w;
  for (int c : children_of(j)) {
    if (!has[static_cast<size_t>(c)]) continue;
    const Vec3 a = predicted * canon.joint(c).offset;
    const Vec3 e = target[static_cast<size_t>(c)] - origin;
    if (a.norm() < 1e-6 || e.norm() < 1e-6) continue;
    from.push_back(a);
    to.push_back(e);
    w.push_back(1.0);
  }
  if (from.empty()) return predicted;
  if (from.size() == 1) return (rotation_between(from[0], to[0]) * predicted).normalized();
  return (best_fit_rotation(from, to, w) * predicted).normalized();
}

bool looks_like_tpose(const std::array<Vec3, kJointCount>& t) {
  auto dir = [&](int a, int c) { return (t[static_cast<size_t>(c)] - t[static_cast<size_t>(a)]).normalized(); };
  const Vec3 up = Vec3::UnitY();
  const bool arms = std::abs(dir(kLeftShoulder, kLeftWrist).dot(up)) < 0.3 &&
                    std::abs(dir(kRightShoulder, kRightWrist).dot(up)) < 0.3;
  const bool legs = dir(kLeftHip, kLeftAnkle).dot(up) < -0.9 && dir(kRightHip, kRightAnkle).dot(up) < -0.9;
  const bool spine = dir(kPelvis, kNeck).dot(up) > 0.9;
  return arms && legs && spine;
}

// Mean distance between two targets over (a sample of) the clip.
// The canonical targets of at most 200 frames spread over the clip: one FK pass over those frames,
// shared by every bone's mean length (docs/ARCHITECTURE.md, "Forward kinematics, once per stage").
std::vector<std::array<Vec3, kJointCount>> sampled_targets(const Motion& source, const RigBinding& b) {
  const int step = std::max(1, source.frame_count() / 200);
  std::vector<std::array<Vec3, kJointCount>> out;
  out.reserve(static_cast<size_t>(source.frame_count() / step + 1));
  WorldPose pose;
  std::array<bool, kJointCount> has;
  for (int f = 0; f < source.frame_count(); f += step) {
    compute_world_pose(source, f, &pose);
    out.emplace_back();
    compute_targets(b, pose.positions, &out.back(), &has);
  }
  return out;
}

double mean_distance(const std::vector<std::array<Vec3, kJointCount>>& targets, int a, int c) {
  double sum = 0;
  for (const auto& t : targets) sum += (t[static_cast<size_t>(c)] - t[static_cast<size_t>(a)]).norm();
  return sum / static_cast<double>(targets.size());
}

// The joints from the root down to `joint`, parents first.
std::vector<int> chain_to(const Skeleton& sk, int joint) {
  std::vector<int> chain;
  for (int j = joint; j >= 0; j = sk.parent(j)) chain.insert(chain.begin(), j);
  return chain;
}

// The world position of the chain's last joint at `frame`: compute_world_pose's arithmetic along
// that one chain, so the value is the same to the bit without a pass over every joint.
Vec3 chain_position(const Motion& motion, int frame, const std::vector<int>& chain) {
  Quat rotation = Quat::Identity();
  Vec3 position = Vec3::Zero();
  for (int j : chain) {
    const Quat& local = motion.rotation(frame, j);
    const Vec3 t = motion.translation(frame, j);
    if (motion.skeleton().parent(j) < 0) {
      rotation = local;
      position = t;
    } else {
      position = position + rotation * t;
      rotation = rotation * local;
    }
  }
  return position;
}

// Drivers of the canonical joints, and the interpolation of unmapped ones between mapped
// neighbours (docs/ARCHITECTURE.md, "Retargeting").
void bind_drivers(RigBinding* binding) {
  RigBinding& b = *binding;
  for (int j = 0; j < kJointCount; ++j) {
    const int s = b.map.source_joint[static_cast<size_t>(j)];
    b.driver[static_cast<size_t>(j)] = s >= 0 ? s : b.driver[static_cast<size_t>(kParents[static_cast<size_t>(j)])];
    b.interp_a[static_cast<size_t>(j)] = -1;
    if (s >= 0) continue;
    int a = kParents[static_cast<size_t>(j)];
    int up_steps = 1;
    while (b.map.source_joint[static_cast<size_t>(a)] < 0) {
      a = kParents[static_cast<size_t>(a)];
      ++up_steps;
    }
    int d = j;
    int down_steps = 0;
    while (d >= 0 && b.map.source_joint[static_cast<size_t>(d)] < 0) {
      const auto& kids = children_of(d);
      d = kids.empty() ? -1 : kids.front();
      ++down_steps;
    }
    if (d < 0) continue;  // nothing mapped below: follows its parent
    b.interp_a[static_cast<size_t>(j)] = b.map.source_joint[static_cast<size_t>(a)];
    b.interp_b[static_cast<size_t>(j)] = b.map.source_joint[static_cast<size_t>(d)];
    b.interp_t[static_cast<size_t>(j)] = static_cast<double>(up_steps) / (up_steps + down_steps);
  }
}

// The canonical skeleton fitted to the reference pose, its bone lengths the mean over the clip;
// sets the binding's corrections and whether the reference is the rest pose.
Skeleton fit_canonical_skeleton(const Motion& source, RigBinding* binding) {
  RigBinding& b = *binding;
  const Skeleton& src = source.skeleton();
  // Reference pose: the rest pose when it is a T-pose, else the first frame.
  std::array<Vec3, kJointCount> t0;
  std::array<bool, kJointCount> has0;
  WorldPose ref = rest_pose(src);
  compute_targets(b, ref.positions, &t0, &has0);
  b.reference_is_rest = looks_like_tpose(t0);
  if (!b.reference_is_rest) {
    compute_world_pose(source, 0, &ref);
    compute_targets(b, ref.positions, &t0, &has0);
  }

  // Canonical world rotations of the reference pose, from template directions plus a facing hint.
  Vec3 left = t0[kLeftHip] - t0[kRightHip];
  left.y() = 0;
  if (left.norm() < 1e-9) left = Vec3::UnitX();
  left.normalize();
  const Vec3 forward = left.cross(Vec3::UnitY()).normalized();

  Skeleton canon = make_canonical_skeleton();
  std::array<Quat, kJointCount> q0;
  const double leg_guess = (t0[kLeftHip] - t0[kLeftKnee]).norm() + (t0[kLeftKnee] - t0[kLeftAnkle]).norm();
  for (int j = 0; j < kJointCount; ++j) {
    std::vector<int> kids;
    for (int c : children_of(j)) {
      if (has0[static_cast<size_t>(c)] && (t0[static_cast<size_t>(c)] - t0[static_cast<size_t>(j)]).norm() > 1e-6) {
        kids.push_back(c);
      }
    }
    const int p = kParents[static_cast<size_t>(j)];
    Quat q = p >= 0 ? q0[static_cast<size_t>(p)] : Quat::Identity();
    if (kids.size() >= 2) {
      std::vector<Vec3> from, to;
      std::vector<double> w;
      for (int c : kids) {
        from.push_back(template_direction(c));
        to.push_back((t0[static_cast<size_t>(c)] - t0[static_cast<size_t>(j)]).normalized());
        w.push_back(1.0);
      }
      q = best_fit_rotation(from, to, w);
    } else if (kids.size() == 1) {
      const int c = kids[0];
      const bool foot = j == kLeftAnkle || j == kRightAnkle;
      q = align_two_axes(template_direction(c), foot ? Vec3::UnitX() : Vec3::UnitZ(),
                         t0[static_cast<size_t>(c)] - t0[static_cast<size_t>(j)], foot ? left : forward);
    }
    q0[static_cast<size_t>(j)] = q.normalized();
    for (int c : children_of(j)) {
      Vec3 off;
      if (has0[static_cast<size_t>(c)]) {
        off = q0[static_cast<size_t>(j)].conjugate() * (t0[static_cast<size_t>(c)] - t0[static_cast<size_t>(j)]);
      } else {
        off = template_direction(c) * 0.15 * leg_guess;
      }
      canon.joint(c).offset = off;
    }
    const Quat& r = ref.rotations[static_cast<size_t>(b.driver[static_cast<size_t>(j)])];
    b.correction[static_cast<size_t>(j)] = (r.conjugate() * q0[static_cast<size_t>(j)]).normalized();
  }
  canon.joint(0).offset = Vec3::Zero();
  // Bone lengths: the mean over the clip, so chains with unmapped joints in between (a two-joint
  // neck) spread their length changes evenly instead of being right only on the reference pose.
  {
    const auto targets = sampled_targets(source, b);
    for (int c = 1; c < kJointCount; ++c) {
      if (!has0[static_cast<size_t>(c)] || canon.joint(c).offset.norm() < 1e-6) continue;
      const double len = mean_distance(targets, kParents[static_cast<size_t>(c)], c);
      canon.joint(c).offset *= len / canon.joint(c).offset.norm();
    }
  }
  return canon;
}

// Every frame of the source on the canonical skeleton `canon`.
Motion retarget_frames(const Motion& source, const RigBinding& b, const Skeleton& canon) {
  Motion out(canon, source.fps(), source.frame_count());
  out.set_source_unit_scale(source.source_unit_scale());
  out.set_source_name(source.source_name());
  WorldPose pose;
  std::array<Vec3, kJointCount> target;
  std::array<bool, kJointCount> has;
  std::array<Quat, kJointCount> world;
  std::array<Vec3, kJointCount> pos;
  for (int f = 0; f < source.frame_count(); ++f) {
    compute_world_pose(source, f, &pose);
    compute_targets(b, pose.positions, &target, &has);
    pos[0] = target[0];
    for (int j = 0; j < kJointCount; ++j) {
      const Quat predicted =
          pose.rotations[static_cast<size_t>(b.driver[static_cast<size_t>(j)])] * b.correction[static_cast<size_t>(j)];
      world[static_cast<size_t>(j)] = aim(j, predicted, pos[static_cast<size_t>(j)], canon, target, has);
      for (int c : children_of(j)) {
        pos[static_cast<size_t>(c)] =
            pos[static_cast<size_t>(j)] + world[static_cast<size_t>(j)] * canon.joint(c).offset;
      }
      const int p = kParents[static_cast<size_t>(j)];
      out.rotation(f, j) =
          p < 0 ? world[0] : (world[static_cast<size_t>(p)].conjugate() * world[static_cast<size_t>(j)]).normalized();
    }
    out.set_root_translation(f, pos[0]);
  }
  return out;
}

// The lowest point a foot joint reaches, the lead-in excluded; the root is lowered by it.
void put_on_floor(Motion* motion, RigBinding* b) {
  Motion& out = *motion;
  WorldPose pose;
  double floor = 1e300;
  for (int f = std::min(b->lead_in_frames, out.frame_count() - 1); f < out.frame_count(); ++f) {
    compute_world_pose(out, f, &pose);
    for (int j : {kLeftAnkle, kRightAnkle, kLeftFoot, kRightFoot})
      floor = std::min(floor, pose.positions[static_cast<size_t>(j)].y());
  }
  b->floor_height = floor;
  for (int f = 0; f < out.frame_count(); ++f) {
    out.set_root_translation(f, out.root_translation(f) - Vec3(0, b->floor_height, 0));
  }
}

}  // namespace

int count_lead_in_frames(const Motion& source) {
  if (source.frame_count() < 3) return 0;
  auto fastest_joint_speed = [&](int f) {
    WorldPose a, b;
    compute_world_pose(source, f, &a);
    compute_world_pose(source, f + 1, &b);
    double d = 0;
    for (size_t j = 0; j < a.positions.size(); ++j) d = std::max(d, (b.positions[j] - a.positions[j]).norm());
    return d * source.fps();
  };
  // A lead-in starts with a jump no performer makes (over 20 m/s between frames 0 and 1) and
  // lasts while some joint still moves faster than 8 m/s, at most 0.25 s.
  if (fastest_joint_speed(0) < 20.0) return 0;
  const int limit = std::min(source.frame_count() - 1, static_cast<int>(0.25 * source.fps()) + 1);
  int f = 1;
  while (f < limit && fastest_joint_speed(f) > 8.0) ++f;
  return f;
}

Vec3 source_position_in_canonical_world(const RigBinding& binding, const Vec3& source_world) {
  return source_world - Vec3(0, binding.floor_height, 0);
}

Expected<Retargeted> retarget_to_canonical(const Motion& source, const RetargetOptions& options) {
  if (source.frame_count() == 0) return InvalidArgument("retarget: the motion has no frames");
  const Skeleton& src = source.skeleton();
  RigBinding b;
  if (options.rig_map != nullptr) {
    auto r = resolve_rig_map(*options.rig_map, src);
    if (!r) return r.status();
    b.map = *r;
  } else {
    auto r = detect_rig(src);
    if (!r) return r.status();
    b.map = *r;
  }

  bind_drivers(&b);
  const Skeleton canon = fit_canonical_skeleton(source, &b);
  b.canonical_skeleton = canon;
  Motion out = retarget_frames(source, b, canon);

  // Lead-in: converters (cgspeed) start some clips with the rest T-pose and blend into the
  // capture over a few frames; those frames are not part of the performance.
  b.lead_in_frames = count_lead_in_frames(source);

  if (options.ground) put_on_floor(&out, &b);

  // Body measures on the canonical T-pose rest.
  const WorldPose rest = rest_pose(canon);
  const double low = std::min({rest.positions[kLeftFoot].y(), rest.positions[kRightFoot].y(),
                               rest.positions[kLeftAnkle].y(), rest.positions[kRightAnkle].y()});
  // The head joint sits at the base of the skull in these rigs; add 0.12 m for the crown.
  b.body_height = rest.positions[kHead].y() - low + 0.12;
  b.leg_length = canon.joint(kLeftKnee).offset.norm() + canon.joint(kLeftAnkle).offset.norm();
  if (!std::isfinite(b.body_height) || !std::isfinite(b.leg_length) || !std::isfinite(b.floor_height)) {
    return InvalidArgument(
        "retarget: the body's measures are not finite numbers (a rest offset or translation too "
        "large to compute with); no body can be measured from this skeleton");
  }
  return Retargeted{std::move(out), std::move(b)};
}

Expected<Motion> transfer_to_source(const Motion& source, const RigBinding& binding, const Motion& original,
                                    const Motion& edited) {
  if (original.frame_count() != source.frame_count() || edited.frame_count() != source.frame_count()) {
    return InvalidArgument("transfer: source, original and edited motions must have the same frame count (" +
                           std::to_string(source.frame_count()) + ", " + std::to_string(original.frame_count()) + ", " +
                           std::to_string(edited.frame_count()) + "); resample first");
  }
  if (original.joint_count() != kJointCount || edited.joint_count() != kJointCount) {
    return InvalidArgument("transfer: original and edited motions must be canonical (22 joints)");
  }
  const Skeleton& sk = source.skeleton();
  const int n = sk.joint_count();
  // Canonical joint driving each source joint (mapped joints only).
  std::vector<int> canon_of(static_cast<size_t>(n), -1);
  for (int j = 0; j < kJointCount; ++j) {
    const int s = binding.map.source_joint[static_cast<size_t>(j)];
    if (s >= 0 && !sk.joint(s).end_site) canon_of[static_cast<size_t>(s)] = j;
  }
  const int pelvis_src = binding.map.source_joint[kPelvis];
  const std::vector<int> pelvis_chain = chain_to(sk, pelvis_src);
  Motion out = source;
  WorldPose src_pose, orig_pose, edit_pose;
  std::vector<Quat> new_world(static_cast<size_t>(n));
  for (int f = 0; f < source.frame_count(); ++f) {
    // A frame the edit left as it was is the source's frame, bit for bit, and its storage stays
    // shared with the source (docs/ARCHITECTURE.md, "Forward kinematics, once per stage").
    if (edited.same_frame(f, original)) continue;
    compute_world_pose(source, f, &src_pose);
    compute_world_pose(original, f, &orig_pose);
    compute_world_pose(edited, f, &edit_pose);
    for (int s = 0; s < n; ++s) {
      const int c = canon_of[static_cast<size_t>(s)];
      const int p = sk.parent(s);
      if (c >= 0) {
        const Quat delta =
            edit_pose.rotations[static_cast<size_t>(c)] * orig_pose.rotations[static_cast<size_t>(c)].conjugate();
        new_world[static_cast<size_t>(s)] = (delta * src_pose.rotations[static_cast<size_t>(s)]).normalized();
      } else {
        new_world[static_cast<size_t>(s)] =
            p < 0 ? source.rotation(f, s) : new_world[static_cast<size_t>(p)] * source.rotation(f, s);
      }
      out.rotation(f, s) =
          p < 0 ? new_world[0]
                : (new_world[static_cast<size_t>(p)].conjugate() * new_world[static_cast<size_t>(s)]).normalized();
    }
    // Move the root so the pelvis follows the edited pelvis.
    const Vec3 want = src_pose.positions[static_cast<size_t>(pelvis_src)] +
                      (edit_pose.positions[kPelvis] - orig_pose.positions[kPelvis]);
    const Vec3 shift = want - chain_position(out, f, pelvis_chain);
    if (sk.joint(0).has_translation()) out.set_root_translation(f, out.root_translation(f) + shift);
  }
  return out;
}

}  // namespace meo
