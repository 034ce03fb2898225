#include "meo/core/bvh/bvh_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "meo/core/io/file_output.hpp"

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
  char buf[64];
  if (std::abs(v) < 5e-7) v = 0.0;  // avoid "-0.000000"
  if (std::abs(v) >= 1e15) {
    // Fixed notation would need hundreds of digits; exponent form reads back exactly.
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 17);
    out->append(buf, ec == std::errc() ? ptr : buf);
    return;
  }
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::fixed, 6);
  if (ec != std::errc()) ptr = buf;
  // Trim trailing zeros to keep files small ("12.500000" -> "12.5").
  char* end = ptr;
  char* dot = std::find(buf, end, '.');
  if (dot != end) {
    while (end > dot + 1 && end[-1] == '0') --end;
    if (end == dot + 1) end = dot;
  }
  out->append(buf, end);
}

void write_joint(const Skeleton& sk, int j, double inv_scale, int depth, std::string* out) {
  const Joint& joint = sk.joint(j);
  const std::string indent(static_cast<size_t>(depth) * 2, ' ');
  if (joint.end_site) {
    *out += indent + "End Site\n" + indent + "{\n" + indent + "  OFFSET ";
  } else {
    *out +=
        indent + (joint.parent < 0 ? "ROOT " : "JOINT ") + joint.name + "\n" + indent + "{\n" + indent + "  OFFSET ";
  }
  for (int k = 0; k < 3; ++k) {
    append_number(out, joint.offset[k] * inv_scale);
    *out += k < 2 ? " " : "\n";
  }
  if (!joint.end_site) {
    *out += indent + "  CHANNELS " + std::to_string(joint.channels.size());
    for (Channel c : joint.channels) *out += std::string(" ") + channel_name(c);
    *out += "\n";
  }
  for (int c = j + 1; c < sk.joint_count(); ++c) {
    if (sk.parent(c) == j) write_joint(sk, c, inv_scale, depth + 1, out);
  }
  *out += indent + "}\n";
}

// Euler angles (degrees) for the joint's rotation channels, in their listed order.
void rotation_values(const Joint& joint, const Quat& q, double out[3], int* count) {
  int axes[3];
  int n = 0;
  for (Channel c : joint.channels) {
    if (c >= Channel::kXrot) axes[n++] = static_cast<int>(c) - static_cast<int>(Channel::kXrot);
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
// uses SMPL order); frame values must follow the written order.
void depth_first(const Skeleton& sk, int j, std::vector<int>* out) {
  out->push_back(j);
  for (int c = j + 1; c < sk.joint_count(); ++c) {
    if (sk.parent(c) == j) depth_first(sk, c, out);
  }
}

}  // namespace

std::string write_bvh_string(const Motion& motion, const BvhWriteOptions& options) {
  const double scale = options.unit_scale > 0 ? options.unit_scale : motion.source_unit_scale();
  const double inv = 1.0 / scale;
  const Skeleton& sk = motion.skeleton();
  std::string out = "HIERARCHY\n";
  if (sk.joint_count() > 0) write_joint(sk, 0, inv, 0, &out);
  out += "MOTION\nFrames: " + std::to_string(motion.frame_count()) + "\nFrame Time: ";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.9g\n", 1.0 / motion.fps());
  out += buf;
  out.reserve(out.size() + static_cast<size_t>(motion.frame_count()) * static_cast<size_t>(sk.joint_count()) * 30);
  std::vector<int> order;
  if (sk.joint_count() > 0) depth_first(sk, 0, &order);
  for (int f = 0; f < motion.frame_count(); ++f) {
    bool first = true;
    for (int j : order) {
      const Joint& joint = sk.joint(j);
      if (joint.channels.empty()) continue;
      const Vec3 t = motion.translation(f, j) * inv;
      double rot[3];
      int nrot = 0;
      rotation_values(joint, motion.rotation(f, j), rot, &nrot);
      int r = 0;
      for (Channel c : joint.channels) {
        if (!first) out += ' ';
        first = false;
        if (c <= Channel::kZpos) {
          append_number(&out, t[static_cast<int>(c)]);
        } else {
          append_number(&out, rot[r++]);
        }
      }
    }
    out += '\n';
  }
  return out;
}

Status write_bvh_file(const Motion& motion, const std::string& path, const BvhWriteOptions& options) {
  // Through a mkstemp temporary beside `path`, renamed into place; never over a non-regular file
  // (include/meo/core/io/file_output.hpp).
  return write_file_atomic(path, write_bvh_string(motion, options));
}

}  // namespace meo
