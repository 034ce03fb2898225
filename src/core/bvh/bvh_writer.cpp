#include "meo/core/bvh/bvh_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "meo/core/bvh/bvh_layout.hpp"
#include "meo/core/bvh/bvh_numbers.hpp"
#include "meo/core/io/file_output.hpp"
#include "meo/core/limits.hpp"

namespace meo {
namespace {

const char* channel_name(Channel c) {
  switch (c) {
    case Channel::kXpos:
      return "Xposition";
    case Channel::kYpos:
      return "Yposition";
    case Channel::kZpos:
      return "Zposition";
    case Channel::kXrot:
      return "Xrotation";
    case Channel::kYrot:
      return "Yrotation";
    case Channel::kZrot:
      return "Zrotation";
  }
  return "?";
}

void append_number(std::string* out, double v) {
  char buf[kBvhNumberBytes];
  out->append(buf, static_cast<size_t>(put_bvh_number(buf, v) - buf));
}

// Children lists, so every walk is linear in the joint count.
std::vector<std::vector<int>> children_of(const Skeleton& sk) {
  std::vector<std::vector<int>> children(static_cast<size_t>(sk.joint_count()));
  for (int c = 1; c < sk.joint_count(); ++c) {
    const int p = sk.parent(c);
    if (p >= 0) children[static_cast<size_t>(p)].push_back(c);
  }
  return children;
}

// Indentation stops growing past this depth, so a deep chain's text grows linearly with its joints,
// not with their square (docs/LIMITS.md).
constexpr int kMaxIndentDepth = 32;

// The hierarchy, depth-first from the root with an explicit stack (no recursion, whatever the depth).
// Errors: an OFFSET that is not finite, or past the bvh_value limit, in the file's unit.
Status write_hierarchy(const Skeleton& sk, const std::vector<std::vector<int>>& children, double inv_scale,
                       double max_value, std::string* out) {
  struct Open {
    int joint;
    size_t next_child;
  };
  std::vector<Open> stack;
  auto indent = [&](size_t depth) { return std::string(std::min<size_t>(depth, kMaxIndentDepth) * 2, ' '); };
  auto open = [&](int j) -> Status {
    const Joint& joint = sk.joint(j);
    const std::string in = indent(stack.size());
    if (joint.end_site) {
      *out += in + "End Site\n" + in + "{\n" + in + "  OFFSET ";
    } else {
      *out += in + (joint.parent < 0 ? "ROOT " : "JOINT ") + joint.name + "\n" + in + "{\n" + in + "  OFFSET ";
    }
    for (int k = 0; k < 3; ++k) {
      const double v = joint.offset[k] * inv_scale;
      if (!std::isfinite(v)) {
        return InvalidArgument("write BVH: joint '" + joint.name + "': its OFFSET is not finite in the chosen unit");
      }
      if (std::abs(v) > max_value) {
        return limit_exceeded("bvh_value", "write BVH: joint '" + joint.name + "': its OFFSET in the chosen unit",
                              std::abs(v));
      }
      append_number(out, v);
      *out += k < 2 ? " " : "\n";
    }
    if (!joint.end_site) {
      *out += in + "  CHANNELS " + std::to_string(joint.channels.size());
      for (Channel c : joint.channels) *out += std::string(" ") + channel_name(c);
      *out += "\n";
    }
    stack.push_back({j, 0});
    return Status::Ok();
  };
  if (Status s = open(0); !s.ok()) return s;
  while (!stack.empty()) {
    Open& top = stack.back();
    const auto& kids = children[static_cast<size_t>(top.joint)];
    if (top.next_child < kids.size()) {
      const int c = kids[top.next_child++];
      if (Status s = open(c); !s.ok()) return s;
      continue;
    }
    stack.pop_back();
    *out += indent(stack.size()) + "}\n";
  }
  return Status::Ok();
}

// Euler angles (degrees) for the joint's rotation channels, in their listed order.
void rotation_values(const Joint& joint, const Quat& q, double out[3], int* count) {
  int axes[3];
  int n = 0;
  for (Channel c : joint.channels) {  // at most one of each axis (check_bvh_layout)
    if (c >= Channel::kXrot && n < 3) axes[n++] = static_cast<int>(c) - static_cast<int>(Channel::kXrot);
  }
  *count = n;
  if (n == 0) return;
  EulerOrder order{};
  // Fewer than three channels: complete the order with the missing axes, drop their angles.
  int m = 0;
  for (int k = 0; k < n; ++k) order[static_cast<size_t>(m++)] = axes[k];
  for (int a = 0; a < 3 && m < 3; ++a) {
    if (std::find(order.begin(), order.begin() + m, a) == order.begin() + m) order[static_cast<size_t>(m++)] = a;
  }
  const Vec3 e = euler_from_quat(q, order);
  for (int k = 0; k < n; ++k) out[k] = rad_to_deg(e[k]);
}

// Joints in the order the hierarchy is written (depth-first from the root). A skeleton only
// promises parents before children, so this can differ from index order (the canonical body
// uses SMPL order); frame values must follow the written order. Iterative, like write_hierarchy.
std::vector<int> depth_first(const std::vector<std::vector<int>>& children) {
  std::vector<int> out;
  if (children.empty()) return out;
  std::vector<int> todo = {0};
  while (!todo.empty()) {
    const int j = todo.back();
    todo.pop_back();
    out.push_back(j);
    const auto& kids = children[static_cast<size_t>(j)];
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) todo.push_back(*it);
  }
  return out;
}

}  // namespace

Expected<std::string> write_bvh_text(const Motion& motion, const BvhWriteOptions& options) {
  if (!std::isfinite(options.unit_scale) || options.unit_scale < 0) {
    return InvalidArgument("write BVH: the unit scale must be a positive number of metres per unit");
  }
  if (Status s = check_unit_scale(options.unit_scale, "write BVH: unit scale"); !s.ok()) return s;
  const double scale = options.unit_scale > 0 ? options.unit_scale : motion.source_unit_scale();
  if (!std::isfinite(scale) || scale <= 0) {
    return InvalidArgument("write BVH: the motion's source unit scale is not a positive number");
  }
  if (Status s = check_fps(motion.fps(), "write BVH: the motion's frame rate"); !s.ok()) return s;
  const double inv = 1.0 / scale;
  const Skeleton& sk = motion.skeleton();
  // Whatever reader or host made the motion, write only what the BVH reader reads back.
  if (Status s = check_bvh_layout(sk, "write BVH"); !s.ok()) return s;
  const Limits lim = limits();
  const int64_t max_bytes = lim.bvh_output_bytes;
  size_t channels = 0;
  for (const Joint& j : sk.joints()) channels += j.channels.size();
  // Every value takes at least two bytes: refuse before writing what cannot fit.
  const double at_least = static_cast<double>(motion.frame_count()) * std::max<double>(1.0, 2.0 * channels);
  if (at_least > static_cast<double>(max_bytes)) {
    return limit_exceeded("bvh_output_bytes", "write BVH: the text would take at least this many bytes", at_least);
  }
  const auto children = children_of(sk);
  std::string out = "HIERARCHY\n";
  if (Status s = write_hierarchy(sk, children, inv, lim.bvh_value, &out); !s.ok()) return s;
  out += "MOTION\nFrames: " + std::to_string(motion.frame_count()) + "\nFrame Time: ";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.9g\n", 1.0 / motion.fps());
  out += buf;
  const double estimate = static_cast<double>(out.size()) +
                          static_cast<double>(motion.frame_count()) * static_cast<double>(sk.joint_count()) * 30;
  out.reserve(static_cast<size_t>(std::min(estimate, static_cast<double>(max_bytes))));
  const std::vector<int> order = depth_first(children);
  // Each frame's line is put together in `line` and appended once.
  std::vector<char> line(channels * (kBvhNumberBytes + 1) + 1);
  for (int f = 0; f < motion.frame_count(); ++f) {
    char* at = line.data();
    for (int j : order) {
      const Joint& joint = sk.joint(j);
      if (joint.channels.empty()) continue;
      const Vec3 t = motion.translation(f, j) * inv;
      double rot[3];
      int nrot = 0;
      rotation_values(joint, motion.rotation(f, j), rot, &nrot);
      int r = 0;
      for (Channel c : joint.channels) {
        const double v = c <= Channel::kZpos ? t[static_cast<int>(c)] : rot[r++];
        if (!std::isfinite(v)) {
          return InvalidArgument("write BVH: frame " + std::to_string(f) + ", joint '" + joint.name + "', " +
                                 channel_name(c) + " is not finite; nothing was written");
        }
        if (std::abs(v) > lim.bvh_value) {
          return limit_exceeded("bvh_value",
                                "write BVH: frame " + std::to_string(f) + ", joint '" + joint.name + "', " +
                                    channel_name(c) + " in the chosen unit",
                                std::abs(v));
        }
        at = put_bvh_number(at, v);
        *at++ = ' ';
      }
    }
    if (at != line.data()) --at;  // the last number's space
    *at++ = '\n';
    out.append(line.data(), static_cast<size_t>(at - line.data()));
    if (out.size() > static_cast<size_t>(max_bytes)) {
      return limit_exceeded("bvh_output_bytes", "write BVH: the text (after frame " + std::to_string(f) + ")",
                            static_cast<double>(out.size()));
    }
  }
  return out;
}

std::string write_bvh_string(const Motion& motion, const BvhWriteOptions& options) {
  auto text = write_bvh_text(motion, options);
  return text.ok() ? std::move(text).value() : std::string();
}

Status write_bvh_file(const Motion& motion, const std::string& path, const BvhWriteOptions& options) {
  auto checked = write_bvh_text(motion, options);
  if (!checked.ok()) return Status(checked.status().code(), path + ": " + checked.status().message());
  // Through a mkstemp temporary beside `path`, renamed into place; never over a non-regular file
  // (include/meo/core/io/file_output.hpp).
  return write_file_atomic(path, checked.value());
}

}  // namespace meo
