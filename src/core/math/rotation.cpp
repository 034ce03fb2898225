#include "meo/core/math/rotation.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace meo {
namespace {

Quat axis_rotation(int axis, double angle) { return Quat(Eigen::AngleAxisd(angle, Vec3::Unit(axis))); }

// +1 for cyclic orders (XYZ, YZX, ZXY), -1 for the others.
double order_parity(const EulerOrder& o) { return ((o[1] - o[0] + 3) % 3 == 1) ? 1.0 : -1.0; }

}  // namespace

Quat quat_from_euler(const Vec3& angles, const EulerOrder& order) {
  return (axis_rotation(order[0], angles[0]) * axis_rotation(order[1], angles[1]) * axis_rotation(order[2], angles[2]))
      .normalized();
}

Vec3 euler_from_quat(const Quat& q, const EulerOrder& order) {
  const Mat3 r = q.normalized().toRotationMatrix();
  const int i = order[0], j = order[1], k = order[2];
  const double s = order_parity(order);
  const double sb = std::clamp(s * r(i, k), -1.0, 1.0);
  Vec3 out;
  out[1] = std::asin(sb);
  if (std::abs(sb) < 1.0 - 1e-12) {
    out[0] = std::atan2(-s * r(j, k), r(k, k));
    out[2] = std::atan2(-s * r(i, j), r(i, i));
  } else {
    // Gimbal lock: only a[0] + a[2] (or the difference) is defined; put it all in a[0].
    out[0] = std::atan2(s * r(k, j), r(j, j));
    out[2] = 0.0;
  }
  return out;
}

Quat quat_from_matrix(const Mat3& m) { return Quat(m).normalized(); }
Mat3 matrix_from_quat(const Quat& q) { return q.normalized().toRotationMatrix(); }

std::array<double, 6> rot6d_from_quat(const Quat& q) {
  const Mat3 m = matrix_from_quat(q);
  return {m(0, 0), m(1, 0), m(2, 0), m(0, 1), m(1, 1), m(2, 1)};
}

Quat quat_from_rot6d(const std::array<double, 6>& r) {
  Vec3 a(r[0], r[1], r[2]);
  Vec3 b(r[3], r[4], r[5]);
  if (a.norm() < 1e-12) a = Vec3::UnitX();
  a.normalize();
  b -= a * a.dot(b);
  if (b.norm() < 1e-12) b = a.unitOrthogonal();
  b.normalize();
  Mat3 m;
  m.col(0) = a;
  m.col(1) = b;
  m.col(2) = a.cross(b);
  return Quat(m).normalized();
}

Quat slerp(const Quat& a, const Quat& b, double t) {
  Quat bb = b;
  if (a.dot(b) < 0) bb = Quat(-b.w(), -b.x(), -b.y(), -b.z());
  return a.slerp(t, bb).normalized();
}

Quat rotation_between(const Vec3& from, const Vec3& to) {
  if (from.norm() < 1e-12 || to.norm() < 1e-12) return Quat::Identity();
  return Quat::FromTwoVectors(from, to).normalized();
}

Quat best_fit_rotation(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const std::vector<double>& weights) {
  Mat3 h = Mat3::Zero();
  size_t heaviest = 0;
  for (size_t n = 0; n < a.size(); ++n) {
    h += weights[n] * b[n] * a[n].transpose();
    if (weights[n] * a[n].norm() > weights[heaviest] * a[heaviest].norm()) heaviest = n;
  }
  Eigen::JacobiSVD<Mat3> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec3 sv = svd.singularValues();
  if (a.empty()) return Quat::Identity();
  if (sv[1] < 1e-9 * std::max(sv[0], 1e-300)) return rotation_between(a[heaviest], b[heaviest]);
  Mat3 d = Mat3::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) d(2, 2) = -1;
  return Quat(Mat3(svd.matrixU() * d * svd.matrixV().transpose())).normalized();
}

Quat align_two_axes(const Vec3& primary_from, const Vec3& secondary_from, const Vec3& primary_to,
                    const Vec3& secondary_to) {
  const Quat swing = rotation_between(primary_from, primary_to);
  const Vec3 axis = primary_to.normalized();
  Vec3 s_from = swing * secondary_from;
  Vec3 s_to = secondary_to;
  s_from -= axis * axis.dot(s_from);
  s_to -= axis * axis.dot(s_to);
  if (s_from.norm() < 1e-6 || s_to.norm() < 1e-6) return swing;
  const double angle = std::atan2(axis.dot(s_from.cross(s_to)), s_from.dot(s_to));
  return (Quat(Eigen::AngleAxisd(angle, axis)) * swing).normalized();
}

}  // namespace meo
