// Rotation helpers on Eigen: Euler angles in any of the six Tait-Bryan orders, the 6D
// representation, slerp and small alignment solvers. Angles are radians unless a name says degrees.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace meo {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Mat3 = Eigen::Matrix3d;

// Axis index: 0 = X, 1 = Y, 2 = Z.
using EulerOrder = std::array<int, 3>;

// R = R_{order[0]}(a[0]) * R_{order[1]}(a[1]) * R_{order[2]}(a[2]) (intrinsic, as BVH reads channels).
Quat quat_from_euler(const Vec3& angles, const EulerOrder& order);

// Inverse of quat_from_euler for distinct axes. The middle angle is in [-pi/2, pi/2]; in gimbal
// lock the last angle is set to zero.
Vec3 euler_from_quat(const Quat& q, const EulerOrder& order);

Quat quat_from_matrix(const Mat3& m);
Mat3 matrix_from_quat(const Quat& q);

// 6D representation: the first two COLUMNS of the rotation matrix, (c0.x c0.y c0.z c1.x c1.y c1.z).
std::array<double, 6> rot6d_from_quat(const Quat& q);
// Gram-Schmidt on the two columns; always returns a valid rotation.
Quat quat_from_rot6d(const std::array<double, 6>& r);

// Shortest-arc slerp; t in [0, 1].
Quat slerp(const Quat& a, const Quat& b, double t);

// Smallest rotation taking direction `from` to direction `to` (need not be unit length).
Quat rotation_between(const Vec3& from, const Vec3& to);

// Rotation R minimising sum w_i |R a_i - b_i|^2 (Kabsch / Wahba). With fewer than two
// non-parallel pairs it falls back to rotation_between on the heaviest pair.
Quat best_fit_rotation(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const std::vector<double>& weights);

// Rotation taking the frame (primary_from, secondary_from) onto (primary_to, secondary_to): the
// primary directions are matched exactly, the secondary ones as well as possible around it.
// Falls back to rotation_between when a secondary is parallel to its primary.
Quat align_two_axes(const Vec3& primary_from, const Vec3& secondary_from, const Vec3& primary_to,
                    const Vec3& secondary_to);

// Makes q have a non-negative w (q and -q are the same rotation).
inline Quat canonical_sign(const Quat& q) { return q.w() < 0 ? Quat(-q.w(), -q.x(), -q.y(), -q.z()) : q; }

constexpr double kPi = 3.14159265358979323846;
inline double deg_to_rad(double d) { return d * kPi / 180.0; }
inline double rad_to_deg(double r) { return r * 180.0 / kPi; }

}  // namespace meo
