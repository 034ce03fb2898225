// Validation and construction of motions from caller arrays; the contract is the "In-memory
// motions" section of include/meo/meo_motion.h and docs/C_API.md.
#include "meo/core/motion_build.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <unordered_set>

#include "meo/core/bvh/bvh_layout.hpp"
#include "meo/core/limits.hpp"

namespace meo {
namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string joint_label(const MotionArrays& a, int64_t j) {
  std::string s = "joint " + std::to_string(j);
  if (a.names != nullptr && a.names[j] != nullptr) s += " ('" + std::string(a.names[j]).substr(0, 60) + "')";
  return s;
}

// A name the BVH writer and reader carry unchanged (include/meo/core/bvh/bvh_layout.hpp).
Status check_name(const char* name, int64_t j) {
  const std::string where = "names[" + std::to_string(j) + "]";
  if (name == nullptr) return InvalidArgument(where + " is NULL");
  const std::string_view s(name);
  if (const char* problem = bvh_name_problem(s)) {
    return InvalidArgument(where + (s.empty() ? "" : " ('" + std::string(s.substr(0, 60)) + "')") + " " + problem);
  }
  return Status::Ok();
}

Status check_parents(const MotionArrays& a) {
  const int64_t n = a.joint_count;
  if (a.parents[0] != -1) {
    return InvalidArgument("parents[0] is " + std::to_string(a.parents[0]) +
                           "; joint 0 is the root and its parent must be -1");
  }
  for (int64_t j = 1; j < n; ++j) {
    const int32_t p = a.parents[j];
    if (p == -1) {
      return InvalidArgument("parents[" + std::to_string(j) + "] is -1: a second root (" + joint_label(a, j) +
                             "); only joint 0 may be the root");
    }
    if (p < -1 || p >= n) {
      return InvalidArgument("parents[" + std::to_string(j) + "] is " + std::to_string(p) +
                             ", not a joint index (0 to " + std::to_string(n - 1) + ")");
    }
    if (p == j)
      return InvalidArgument("parents[" + std::to_string(j) + "] is " + std::to_string(p) +
                             ": a joint cannot be its own parent (a cycle)");
  }
  // A cycle among later joints reads as a forward reference too; name it as the cycle it is.
  std::vector<uint8_t> state(static_cast<size_t>(n), 0);  // 0 unseen, 1 on the current walk, 2 reaches the root
  state[0] = 2;
  for (int64_t j = 1; j < n; ++j) {
    std::vector<int64_t> walk;
    int64_t k = j;
    while (state[static_cast<size_t>(k)] == 0) {
      state[static_cast<size_t>(k)] = 1;
      walk.push_back(k);
      k = a.parents[k];
    }
    if (state[static_cast<size_t>(k)] == 1) {
      std::string cycle = std::to_string(k);
      for (int64_t c = a.parents[k]; c != k; c = a.parents[c]) cycle += " -> " + std::to_string(c);
      cycle += " -> " + std::to_string(k);
      return InvalidArgument("parents form a cycle (joints " + cycle + "); every joint must lead to the root");
    }
    for (int64_t w : walk) state[static_cast<size_t>(w)] = 2;
  }
  for (int64_t j = 1; j < n; ++j) {
    const int32_t p = a.parents[j];
    if (p > j) {
      return InvalidArgument("parents[" + std::to_string(j) + "] is " + std::to_string(p) + ", a forward reference (" +
                             joint_label(a, j) + "); a parent must come before its children");
    }
  }
  return Status::Ok();
}

bool is_identity(const Quat& q) { return q.x() == 0.0 && q.y() == 0.0 && q.z() == 0.0 && q.w() == 1.0; }

}  // namespace

bool unit_quaternion(const double* xyzw, Quat* out, std::string* problem) {
  const double x = xyzw[0], y = xyzw[1], z = xyzw[2], w = xyzw[3];
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(w)) {
    *problem = "(" + num(x) + ", " + num(y) + ", " + num(z) + ", " + num(w) + ") is not finite";
    return false;
  }
  const double n2 = x * x + y * y + z * z + w * w;
  const double norm = std::sqrt(n2);
  if (!(std::abs(norm - 1.0) <= kBuildUnitTolerance)) {
    *problem = "(" + num(x) + ", " + num(y) + ", " + num(z) + ", " + num(w) + ") has length " + num(norm) +
               ", not 1 (a unit quaternion (x, y, z, w) is expected; lengths within 1e-3 of 1 are normalised)";
    return false;
  }
  *out = n2 == 1.0 ? Quat(w, x, y, z) : Quat(w / norm, x / norm, y / norm, z / norm);
  return true;
}

Expected<std::vector<Quat>> rest_rotations_from(const double* rest_rotations, int joint_count) {
  std::vector<Quat> out(static_cast<size_t>(joint_count), Quat::Identity());
  if (rest_rotations == nullptr) return out;
  std::string problem;
  for (int j = 0; j < joint_count; ++j) {
    if (!unit_quaternion(rest_rotations + static_cast<size_t>(j) * 4, &out[static_cast<size_t>(j)], &problem)) {
      return InvalidArgument("rest_rotations: joint " + std::to_string(j) + ": " + problem);
    }
  }
  return out;
}

std::string end_site_name(const std::string& parent_name, int k) {
  return parent_name + (k <= 1 ? "_End" : "_End" + std::to_string(k));
}

namespace {

std::string raise_hint(const char* name) {
  return std::string("; raise it with meo_limit_set(\"") + name + "\", ...) (docs/LIMITS.md)";
}

// Sizes first, before anything is allocated: the counts, the frame rate and the unit within the
// process-wide bounds (include/meo/core/limits.hpp, docs/LIMITS.md).
Status check_counts(const MotionArrays& a, const Limits& lim) {
  if (a.joint_count < 1) {
    return InvalidArgument("joint_count is " + std::to_string(a.joint_count) + "; a skeleton needs at least 1 joint");
  }
  if (a.joint_count > lim.joints) {
    return InvalidArgument("joint_count " + std::to_string(a.joint_count) + " is past the joints limit of " +
                           std::to_string(lim.joints) + raise_hint("joints"));
  }
  if (!std::isfinite(a.fps) || a.fps < lim.min_fps || a.fps > lim.max_fps) {
    return InvalidArgument("fps is " + num(a.fps) + "; it must be a number of frames per second from " +
                           num(lim.min_fps) + " to " + num(lim.max_fps));
  }
  if (a.frame_count < 1) {
    return InvalidArgument("frame_count is " + std::to_string(a.frame_count) + "; a motion needs at least 1 frame");
  }
  if (a.frame_count > lim.frames) {
    return InvalidArgument("frame_count " + std::to_string(a.frame_count) + " is past the frames limit of " +
                           std::to_string(lim.frames) + raise_hint("frames"));
  }
  if (static_cast<double>(a.frame_count) * static_cast<double>(a.joint_count) > static_cast<double>(lim.frame_joints)) {
    return InvalidArgument("frame_count x joint_count = " + std::to_string(a.frame_count) + " x " +
                           std::to_string(a.joint_count) + " is past the frame_joints limit of " +
                           std::to_string(lim.frame_joints) + raise_hint("frame_joints"));
  }
  if (!std::isfinite(a.unit_scale) || a.unit_scale < 0) {
    return InvalidArgument("unit_scale is " + num(a.unit_scale) +
                           "; it must be metres per unit (> 0), or 0 for metres");
  }
  return check_unit_scale(a.unit_scale, "unit_scale");
}

// Every array given, the frame arrays of the length the counts ask.
Status check_arrays(const MotionArrays& a) {
  const size_t joints = static_cast<size_t>(a.joint_count);
  const size_t frames = static_cast<size_t>(a.frame_count);
  if (a.names == nullptr) return InvalidArgument("names is NULL");
  if (a.parents == nullptr) return InvalidArgument("parents is NULL");
  if (a.rest_offsets == nullptr) return InvalidArgument("rest_offsets is NULL");
  if (a.local_rotations.data == nullptr) return InvalidArgument("local_rotations is NULL");
  if (a.root_translations.data == nullptr) return InvalidArgument("root_translations is NULL");
  if (a.local_rotations.size != frames * joints * 4) {
    return InvalidArgument("local_rotations has " + std::to_string(a.local_rotations.size) +
                           " doubles (rotations_len); frame_count x joint_count x 4 = " + std::to_string(frames) +
                           " x " + std::to_string(joints) + " x 4 = " + std::to_string(frames * joints * 4) +
                           " needed");
  }
  if (a.root_translations.size != frames * 3) {
    return InvalidArgument("root_translations has " + std::to_string(a.root_translations.size) +
                           " doubles (translations_len); frame_count x 3 = " + std::to_string(frames * 3) + " needed");
  }
  return Status::Ok();
}

// The skeleton description: unique valid names, parents before their children, finite offsets
// the BVH writer and reader hold.
Status check_skeleton_arrays(const MotionArrays& a, const Limits& lim) {
  const size_t joints = static_cast<size_t>(a.joint_count);
  std::unordered_set<std::string_view> seen;
  for (size_t j = 0; j < joints; ++j) {
    if (Status s = check_name(a.names[j], static_cast<int64_t>(j)); !s.ok()) return s;
    if (!seen.insert(a.names[j]).second) {
      return InvalidArgument("names[" + std::to_string(j) + "] ('" + std::string(a.names[j]).substr(0, 60) +
                             "') is a duplicate; joint names must be unique");
    }
  }
  if (Status s = check_parents(a); !s.ok()) return s;
  for (size_t j = 0; j < joints; ++j) {
    for (int k = 0; k < 3; ++k) {
      const double v = a.rest_offsets[j * 3 + static_cast<size_t>(k)];
      if (!std::isfinite(v)) {
        return InvalidArgument("rest_offsets: " + joint_label(a, static_cast<int64_t>(j)) + ", axis " +
                               std::to_string(k) + " is " + num(v) + ", not finite");
      }
      if (std::abs(v) > lim.bvh_value) {  // what the BVH writer and reader hold (docs/LIMITS.md)
        return limit_exceeded(
            "bvh_value", "rest_offsets: " + joint_label(a, static_cast<int64_t>(j)) + ", axis " + std::to_string(k),
            std::abs(v));
      }
    }
  }
  return Status::Ok();
}

// End Sites: a leaf whose name is what the BVH reader would call it and whose rotation is the
// identity in every frame saves as an End Site; any other joint keeps its rotation channels.
// Either way save -> load gives back the same names, parents and values (docs/C_API.md). These are
// the leaves named so; their rotations are checked later.
std::vector<char> end_site_candidates(const MotionArrays& a) {
  const size_t joints = static_cast<size_t>(a.joint_count);
  std::vector<int> children(joints, 0);
  for (size_t j = 1; j < joints; ++j) ++children[static_cast<size_t>(a.parents[j])];
  std::vector<int> end_sites(joints, 0);
  std::vector<char> candidate(joints, 0);
  for (size_t j = 1; j < joints; ++j) {
    const size_t p = static_cast<size_t>(a.parents[j]);
    if (children[j] == 0 && a.names[j] == end_site_name(a.names[p], end_sites[p] + 1)) {
      candidate[j] = 1;
      ++end_sites[p];
    }
  }
  return candidate;
}

// Joint j's rotation at frame f, after its rest rotation when there are rest rotations.
bool rotation_at(const MotionArrays& a, const std::vector<Quat>& rest, size_t f, size_t j, Quat* q,
                 std::string* problem) {
  const size_t joints = static_cast<size_t>(a.joint_count);
  if (!unit_quaternion(a.local_rotations.data + (f * joints + j) * 4, q, problem)) return false;
  if (a.rest_rotations != nullptr) *q = (rest[j] * *q).normalized();
  return true;
}

// Pass 1 over the frames: every value checked, End Site candidates that rotate dropped (and
// the numbering of their later siblings with them). Nothing is stored yet, so a large clip is
// not held twice.
Status check_frames(const MotionArrays& a, const std::vector<Quat>& rest, const Limits& lim,
                    std::vector<char>* candidate) {
  const size_t joints = static_cast<size_t>(a.joint_count);
  const size_t frames = static_cast<size_t>(a.frame_count);
  std::string problem;
  for (size_t f = 0; f < frames; ++f) {
    for (size_t j = 0; j < joints; ++j) {
      Quat q;
      if (!rotation_at(a, rest, f, j, &q, &problem)) {
        return InvalidArgument("local_rotations: frame " + std::to_string(f) + ", " +
                               joint_label(a, static_cast<int64_t>(j)) + ": " + problem);
      }
      if ((*candidate)[j] && !is_identity(q)) (*candidate)[j] = 0;
    }
    for (int k = 0; k < 3; ++k) {
      const double v = a.root_translations.data[f * 3 + static_cast<size_t>(k)];
      if (!std::isfinite(v)) {
        return InvalidArgument("root_translations: frame " + std::to_string(f) + ", axis " + std::to_string(k) +
                               " is " + num(v) + ", not finite");
      }
      if (std::abs(v) > lim.bvh_value) {
        return limit_exceeded(
            "bvh_value", "root_translations: frame " + std::to_string(f) + ", axis " + std::to_string(k), std::abs(v));
      }
    }
  }
  return Status::Ok();
}

// The skeleton, offsets in metres. Renumbered: a dropped candidate is a plain joint, so a later
// sibling's expected name shifts.
Skeleton make_skeleton(const MotionArrays& a, const std::vector<char>& candidate, double scale) {
  const size_t joints = static_cast<size_t>(a.joint_count);
  std::vector<int> end_sites(joints, 0);
  Skeleton sk;
  for (size_t j = 0; j < joints; ++j) {
    Joint joint;
    joint.name = a.names[j];
    joint.parent = a.parents[j];
    for (int k = 0; k < 3; ++k) joint.offset[k] = a.rest_offsets[j * 3 + static_cast<size_t>(k)] * scale;
    if (candidate[j]) {
      const size_t p = static_cast<size_t>(joint.parent);
      joint.end_site = joint.name == end_site_name(a.names[p], end_sites[p] + 1);
      if (joint.end_site) ++end_sites[p];
    }
    if (j == 0) joint.channels = {Channel::kXpos, Channel::kYpos, Channel::kZpos};
    if (!joint.end_site) joint.channels.insert(joint.channels.end(), {Channel::kZrot, Channel::kXrot, Channel::kYrot});
    sk.add_joint(std::move(joint));
  }
  return sk;
}

}  // namespace

Expected<Motion> build_motion(const MotionArrays& a) {
  const Limits lim = limits();
  if (Status s = check_counts(a, lim); !s.ok()) return s;
  const double scale = a.unit_scale == 0 ? 1.0 : a.unit_scale;
  const size_t joints = static_cast<size_t>(a.joint_count);
  const size_t frames = static_cast<size_t>(a.frame_count);
  if (Status s = check_arrays(a); !s.ok()) return s;
  if (Status s = check_skeleton_arrays(a, lim); !s.ok()) return s;
  auto rest = rest_rotations_from(a.rest_rotations, static_cast<int>(joints));
  if (!rest) return rest.status();
  std::vector<char> candidate = end_site_candidates(a);
  if (Status s = check_frames(a, *rest, lim, &candidate); !s.ok()) return s;

  Motion m(make_skeleton(a, candidate, scale), a.fps, static_cast<int>(frames));
  m.set_source_unit_scale(scale);
  m.set_source_name("<arrays>");
  std::string problem;
  for (size_t f = 0; f < frames; ++f) {
    const int fi = static_cast<int>(f);
    for (size_t j = 0; j < joints; ++j) {
      if (m.skeleton().joint(static_cast<int>(j)).end_site) continue;  // identity already
      Quat q;
      rotation_at(a, *rest, f, j, &q, &problem);  // checked in pass 1
      m.rotation(fi, static_cast<int>(j)) = q;
    }
    const double* t = a.root_translations.data + f * 3;
    m.set_root_translation(fi, Vec3(t[0], t[1], t[2]) * scale);
  }
  return m;
}

}  // namespace meo
