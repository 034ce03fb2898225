#include "meo/core/metrics/motion_features.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "meo/core/fk.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo {
using namespace canonical;

namespace {

Vec3 horizontal(const Vec3& v) { return Vec3(v.x(), 0, v.z()); }

double angle_deg(const Vec3& a, const Vec3& b) { return rad_to_deg(std::atan2(a.cross(b).norm(), a.dot(b))); }

}  // namespace

const std::vector<const char*>& geometric_feature_names() {
  static const std::vector<const char*> names = {"left hand above head",
                                                 "right hand above head",
                                                 "left hand above neck",
                                                 "right hand above neck",
                                                 "left hand in front of chest",
                                                 "right hand in front of chest",
                                                 "left hand behind the body",
                                                 "right hand behind the body",
                                                 "left hand out to the side",
                                                 "right hand out to the side",
                                                 "hands close together",
                                                 "left elbow bent",
                                                 "right elbow bent",
                                                 "left arm raised sideways",
                                                 "right arm raised sideways",
                                                 "left foot raised",
                                                 "right foot raised",
                                                 "left foot in front",
                                                 "right foot in front",
                                                 "left foot behind",
                                                 "right foot behind",
                                                 "left knee bent",
                                                 "right knee bent",
                                                 "left knee raised to the hip",
                                                 "right knee raised to the hip",
                                                 "feet wide apart",
                                                 "feet crossed",
                                                 "both feet off the ground",
                                                 "trunk bent forward",
                                                 "trunk leaning back",
                                                 "head bent down",
                                                 "hips low"};
  return names;
}

Eigen::VectorXd geometric_features(const Motion& m) {
  Eigen::VectorXd acc = Eigen::VectorXd::Zero(kGeometricFeatures);
  const int n = m.frame_count();
  if (n == 0) return acc;
  const WorldPose rest = rest_pose(m.skeleton());
  const double leg = (rest.positions[kLeftHip] - rest.positions[kLeftAnkle]).norm();
  const double shoulders = (rest.positions[kLeftShoulder] - rest.positions[kRightShoulder]).norm();
  const double rest_pelvis =
      rest.positions[kPelvis].y() - std::min(rest.positions[kLeftAnkle].y(), rest.positions[kRightAnkle].y());
  WorldPose pose;
  double floor = 1e9;
  for (int f = 0; f < n; ++f) {
    compute_world_pose(m, f, &pose);
    for (int j : {kLeftAnkle, kRightAnkle, kLeftFoot, kRightFoot})
      floor = std::min(floor, pose.positions[static_cast<size_t>(j)].y());
  }
  for (int frame = 0; frame < n; ++frame) {
    compute_world_pose(m, frame, &pose);
    const auto& q = pose.positions;
    auto P = [&](int j) { return q[static_cast<size_t>(j)]; };
    Vec3 left = horizontal(P(kLeftHip) - P(kRightHip));
    left = left.norm() > 1e-9 ? Vec3(left.normalized()) : Vec3::UnitX();
    const Vec3 fwd = left.cross(Vec3::UnitY()).normalized();
    const Vec3 chest = P(kSpine3);
    auto ahead = [&](int j) { return (P(j) - chest).dot(fwd); };
    auto side = [&](int j, double sign) { return (P(j) - P(kPelvis)).dot(left) * sign; };
    auto lifted = [&](int ankle, int toe) { return std::min(P(ankle).y(), P(toe).y()) - floor; };
    const double l_lift = lifted(kLeftAnkle, kLeftFoot), r_lift = lifted(kRightAnkle, kRightFoot);
    const Vec3 trunk = P(kNeck) - P(kPelvis);
    const double trunk_pitch = rad_to_deg(std::atan2(trunk.dot(fwd), trunk.y()));
    const Vec3 head_fwd = pose.rotations[kHead] * Vec3::UnitZ();
    const bool holds[kGeometricFeatures] = {
        P(kLeftWrist).y() > P(kHead).y(),
        P(kRightWrist).y() > P(kHead).y(),
        P(kLeftWrist).y() > P(kNeck).y(),
        P(kRightWrist).y() > P(kNeck).y(),
        ahead(kLeftWrist) > 0.25 * leg,
        ahead(kRightWrist) > 0.25 * leg,
        ahead(kLeftWrist) < -0.15 * leg,
        ahead(kRightWrist) < -0.15 * leg,
        side(kLeftWrist, 1) > 1.2 * shoulders,
        side(kRightWrist, -1) > 1.2 * shoulders,
        (P(kLeftWrist) - P(kRightWrist)).norm() < 0.3 * shoulders,
        angle_deg(P(kLeftElbow) - P(kLeftShoulder), P(kLeftWrist) - P(kLeftElbow)) > 60,
        angle_deg(P(kRightElbow) - P(kRightShoulder), P(kRightWrist) - P(kRightElbow)) > 60,
        angle_deg(P(kLeftElbow) - P(kLeftShoulder), Vec3(0, -1, 0)) > 60,
        angle_deg(P(kRightElbow) - P(kRightShoulder), Vec3(0, -1, 0)) > 60,
        l_lift > 0.05 * leg,
        r_lift > 0.05 * leg,
        (P(kLeftAnkle) - P(kPelvis)).dot(fwd) > 0.3 * leg,
        (P(kRightAnkle) - P(kPelvis)).dot(fwd) > 0.3 * leg,
        (P(kLeftAnkle) - P(kPelvis)).dot(fwd) < -0.3 * leg,
        (P(kRightAnkle) - P(kPelvis)).dot(fwd) < -0.3 * leg,
        angle_deg(P(kLeftKnee) - P(kLeftHip), P(kLeftAnkle) - P(kLeftKnee)) > 45,
        angle_deg(P(kRightKnee) - P(kRightHip), P(kRightAnkle) - P(kRightKnee)) > 45,
        P(kLeftKnee).y() > P(kLeftHip).y() - 0.15 * leg,
        P(kRightKnee).y() > P(kRightHip).y() - 0.15 * leg,
        std::fabs((P(kLeftAnkle) - P(kRightAnkle)).dot(left)) > 1.5 * shoulders,
        (P(kLeftAnkle) - P(kRightAnkle)).dot(left) < 0,
        l_lift > 0.05 * leg && r_lift > 0.05 * leg,
        trunk_pitch > 30,
        trunk_pitch < -15,
        head_fwd.y() < -0.5,
        P(kPelvis).y() - floor < 0.75 * rest_pelvis,
    };
    for (int k = 0; k < kGeometricFeatures; ++k) acc[k] += holds[k] ? 1.0 : 0.0;
  }
  return acc / n;
}

Eigen::VectorXd kinetic_features(const Motion& m) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(kKineticFeatures);
  const int n = m.frame_count();
  if (n < 3) return out;
  const auto pos = compute_world_positions(m, 0, n);
  const double dt = 1.0 / m.fps();
  auto at = [&](int f, int j) { return pos[static_cast<size_t>(f) * kJointCount + static_cast<size_t>(j)]; };
  for (int j = 0; j < kJointCount; ++j) {
    double kh = 0, kv = 0, power = 0;
    for (int f = 1; f + 1 < n; ++f) {
      const Vec3 v = (at(f + 1, j) - at(f - 1, j)) / (2 * dt);
      const Vec3 a = (at(f + 1, j) - 2 * at(f, j) + at(f - 1, j)) / (dt * dt);
      kh += 0.5 * (v.x() * v.x() + v.z() * v.z());
      kv += 0.5 * v.y() * v.y();
      power += std::fabs(a.dot(v));
    }
    const double count = n - 2;
    out[3 * j] = kh / count;
    out[3 * j + 1] = kv / count;
    out[3 * j + 2] = power / count;
  }
  return out;
}

Expected<double> frechet_distance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.cols() != b.cols()) return InvalidArgument("frechet_distance: the feature sets differ in width");
  if (a.rows() < 2 || b.rows() < 2) return InvalidArgument("frechet_distance: each set needs at least 2 samples");
  const Eigen::VectorXd ma = a.colwise().mean(), mb = b.colwise().mean();
  const Eigen::MatrixXd ca = a.rowwise() - ma.transpose(), cb = b.rowwise() - mb.transpose();
  const Eigen::MatrixXd sa = ca.transpose() * ca / static_cast<double>(a.rows() - 1);
  const Eigen::MatrixXd sb = cb.transpose() * cb / static_cast<double>(b.rows() - 1);
  // Tr((Sa Sb)^(1/2)) = Tr((Sa^(1/2) Sb Sa^(1/2))^(1/2)), a symmetric PSD matrix.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ea(sa);
  const Eigen::VectorXd root = ea.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  const Eigen::MatrixXd sqrt_a = ea.eigenvectors() * root.asDiagonal() * ea.eigenvectors().transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> em(sqrt_a * sb * sqrt_a);
  const double cross = em.eigenvalues().cwiseMax(0.0).cwiseSqrt().sum();
  // The distance is never negative; rank-deficient covariances leave rounding error of that sign.
  return std::max(0.0, (ma - mb).squaredNorm() + sa.trace() + sb.trace() - 2.0 * cross);
}

namespace {

template <typename F>
Expected<double> fid_of(const std::vector<const Motion*>& a, const std::vector<const Motion*>& b, int width,
                        F features) {
  Eigen::MatrixXd fa(static_cast<Eigen::Index>(a.size()), width), fb(static_cast<Eigen::Index>(b.size()), width);
  for (size_t i = 0; i < a.size(); ++i) fa.row(static_cast<Eigen::Index>(i)) = features(*a[i]).transpose();
  for (size_t i = 0; i < b.size(); ++i) fb.row(static_cast<Eigen::Index>(i)) = features(*b[i]).transpose();
  return frechet_distance(fa, fb);
}

}  // namespace

Expected<double> fid_geometric(const std::vector<const Motion*>& a, const std::vector<const Motion*>& b) {
  return fid_of(a, b, kGeometricFeatures, geometric_features);
}

Expected<double> fid_kinetic(const std::vector<const Motion*>& a, const std::vector<const Motion*>& b) {
  return fid_of(a, b, kKineticFeatures, kinetic_features);
}

double foot_skating(const Motion& m, double speed) {
  const int n = m.frame_count();
  if (n < 2) return 0.0;
  const auto pos = compute_world_positions(m, 0, n);
  auto at = [&](int f, int j) { return pos[static_cast<size_t>(f) * kJointCount + static_cast<size_t>(j)]; };
  double floor = 1e9;
  for (int f = 0; f < n; ++f) {
    for (int j : {kLeftAnkle, kRightAnkle, kLeftFoot, kRightFoot}) floor = std::min(floor, at(f, j).y());
  }
  int contacts = 0, skating = 0;
  for (int f = 1; f < n; ++f) {
    for (auto [ankle, toe] : {std::pair<int, int>{kLeftAnkle, kLeftFoot}, {kRightAnkle, kRightFoot}}) {
      const int low = at(f, toe).y() < at(f, ankle).y() ? toe : ankle;
      if (at(f, low).y() - floor > 0.05) continue;
      ++contacts;
      if (horizontal(at(f, low) - at(f - 1, low)).norm() * m.fps() > speed) ++skating;
    }
  }
  return contacts ? static_cast<double>(skating) / contacts : 0.0;
}

}  // namespace meo
