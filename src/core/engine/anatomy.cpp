#include "meo/core/engine/anatomy.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "meo/core/rig/canonical_body.hpp"

namespace meo {
using namespace canonical;
using program::Amount;
using program::Direction;

namespace {

bool is_left(int joint) {
  return joint == kLeftHip || joint == kLeftShoulder || joint == kLeftKnee || joint == kLeftElbow;
}

int child_of(int joint) {
  switch (joint) {
    case kLeftHip:
      return kLeftKnee;
    case kRightHip:
      return kRightKnee;
    case kLeftKnee:
      return kLeftAnkle;
    case kRightKnee:
      return kRightAnkle;
    case kLeftShoulder:
      return kLeftElbow;
    case kRightShoulder:
      return kRightElbow;
    case kLeftElbow:
      return kLeftWrist;
    case kRightElbow:
      return kRightWrist;
    default:
      return -1;
  }
}

Vec3 polar(double elevation_deg, bool sagittal, bool left) {
  const double e = deg_to_rad(elevation_deg);
  if (sagittal) return Vec3(0, -std::cos(e), std::sin(e));
  return Vec3((left ? 1 : -1) * std::sin(e), -std::cos(e), 0);
}

// Limit direction of a ball joint in its body frame (pelvis for hips, chest for shoulders).
Vec3 limit_direction(int joint, Direction dir) {
  const bool left = is_left(joint);
  const bool hip = joint == kLeftHip || joint == kRightHip;
  if (dir == Direction::kFlex) return polar(hip ? 110 : 170, true, left);
  if (dir == Direction::kExtend) return polar(hip ? -30 : -50, true, left);
  if (dir == Direction::kAbduct) return polar(hip ? 50 : 170, false, left);
  // adduct: the thigh crosses the other leg; the arm comes down across the front of the body.
  if (hip) return polar(-20, false, left);
  return Vec3((left ? -1 : 1) * 0.2, -0.9, 0.4).normalized();
}

Quat body_frame(const PoseEditor& pose, int joint) {
  const bool hip = joint == kLeftHip || joint == kRightHip;
  return pose.world_rotation(hip ? kPelvis : kSpine3);
}

// Elevation limits of the anatomical planes (degrees; 0 = the bone hangs straight down).
double plane_limit(int joint, Direction dir) {
  const bool hip = joint == kLeftHip || joint == kRightHip;
  if (dir == Direction::kFlex) return hip ? 110 : 170;
  if (dir == Direction::kExtend) return hip ? -30 : -50;
  return hip ? 50 : 170;  // abduct
}

// The bone's elevation in the anatomical plane of `dir` (degrees; 0 = hanging straight down, toward
// the limit positive), in its body frame: the sagittal plane for flex / extend, the frontal plane for
// abduct (docs/ENGINE.md, "Anatomical planes"). False for adduction, or when the bone lies
// almost along the plane's normal (its elevation in the plane is then undefined).
bool plane_elevation(const PoseEditor& pose, int joint, Direction dir, double* elevation) {
  const bool sagittal = dir == Direction::kFlex || dir == Direction::kExtend;
  if (!sagittal && dir != Direction::kAbduct) return false;
  const Vec3 local =
      body_frame(pose, joint).conjugate() * (pose.position(child_of(joint)) - pose.position(joint)).normalized();
  const double across = sagittal ? local.z() : (is_left(joint) ? 1.0 : -1.0) * local.x();  // along the swing
  if (std::hypot(across, local.y()) < 0.3) return false;
  *elevation = rad_to_deg(std::atan2(across, -local.y()));
  // Raising toward a limit above the head: a bone already past the top (behind / across) comes back to it.
  if (plane_limit(joint, dir) > 90 && *elevation < -90) *elevation += 360;
  return true;
}

// Flexion / extension swing a hip or shoulder in the sagittal plane of its body frame (about the
// frame's left axis), abduction in the frontal plane (about its forward axis), so a hanging arm
// flexes forward and up, never out through the side as a shortest arc toward the limit direction
// can. The elevation moves `fraction` of the way to the plane's limit. Returns false (nothing done)
// where plane_elevation is undefined.
bool rotate_in_plane(PoseEditor* pose, int joint, Direction dir, double fraction) {
  double elevation = 0;
  if (!plane_elevation(*pose, joint, dir, &elevation)) return false;
  const bool sagittal = dir == Direction::kFlex || dir == Direction::kExtend;
  const double side = is_left(joint) ? 1.0 : -1.0;
  const double delta = deg_to_rad(fraction * (plane_limit(joint, dir) - elevation));
  const Vec3 axis = sagittal ? Vec3(-Vec3::UnitX()) : Vec3(side * Vec3::UnitZ());
  pose->rotate_world(joint, Quat(Eigen::AngleAxisd(delta, body_frame(*pose, joint) * axis)));
  return true;
}

double hinge_limit(int joint, Direction dir) {
  const bool knee = joint == kLeftKnee || joint == kRightKnee;
  if (dir == Direction::kFlex) return knee ? 150 : 145;
  return 0;
}

double bend_of(const PoseEditor& pose, int mid) {
  const int upper = kParents[static_cast<size_t>(mid)];
  const int end = child_of(mid);
  const Vec3 u = pose.position(mid) - pose.position(upper);
  const Vec3 l = pose.position(end) - pose.position(mid);
  const Vec3 axis = default_hinge_axis(pose, mid);
  const double angle = rad_to_deg(std::atan2(u.cross(l).norm(), u.dot(l)));
  // Hyperextension (bending the wrong way) counts as negative.
  return u.cross(l).dot(axis) < -1e-9 && angle > 1.0 ? -angle : angle;
}

int toe_of(int ankle) { return ankle == kLeftAnkle ? kLeftFoot : kRightFoot; }

// The angle between the shin (ankle to knee) and the foot (ankle to toe joint), degrees.
double shin_foot_angle(const Vec3& knee, const Vec3& ankle, const Vec3& toe) {
  const Vec3 shin = knee - ankle, foot = toe - ankle;
  return rad_to_deg(std::atan2(shin.cross(foot).norm(), shin.dot(foot)));
}

// The ankle's flexion: the clip's standing shin-to-foot angle less the pose's (toes toward the
// shin, dorsiflexion, positive).
double ankle_flexion(const PoseEditor& pose, int ankle, const MeasureReference& ref) {
  const int knee = kParents[static_cast<size_t>(ankle)];
  return ref.ankle_standing[ankle == kLeftAnkle ? 0 : 1] -
         shin_foot_angle(pose.position(knee), pose.position(ankle), pose.position(toe_of(ankle)));
}

double trunk_pitch(const PoseEditor& pose) {
  const Vec3 t = pose.world_rotation(kPelvis).conjugate() * (pose.position(kNeck) - pose.position(kSpine1));
  return rad_to_deg(std::atan2(t.z(), t.y()));
}

double head_pitch(const PoseEditor& pose) {
  const Vec3 f = pose.world_rotation(kSpine3).conjugate() * (pose.world_rotation(kHead) * Vec3::UnitZ());
  return rad_to_deg(std::atan2(-f.y(), f.z()));
}

}  // namespace

double rotation_fraction(Amount amount) {
  if (amount == Amount::kSlightly) return 0.25;
  if (amount == Amount::kALot) return 0.85;
  return 0.5;
}

double stretch_rotation_fraction(Amount amount, double distance) {
  const double cap = amount == Amount::kSlightly ? 15.0 : (amount == Amount::kALot ? 45.0 : 30.0);
  const double fraction = rotation_fraction(amount);
  return distance > 1e-9 ? std::min(fraction, cap / distance) : fraction;
}

MeasureReference measure_reference(const MotionAnalysis& loaded) {
  MeasureReference ref;
  for (int ankle : {kLeftAnkle, kRightAnkle}) {
    const int knee = kParents[static_cast<size_t>(ankle)];
    std::vector<double> angles;
    for (int f = 0; f < loaded.frame_count(); ++f) {
      if (!loaded.in_contact(f, ankle)) continue;
      angles.push_back(
          shin_foot_angle(loaded.position(f, knee), loaded.position(f, ankle), loaded.position(f, toe_of(ankle))));
    }
    if (angles.empty()) continue;
    std::nth_element(angles.begin(), angles.begin() + static_cast<long>(angles.size() / 2), angles.end());
    ref.ankle_standing[ankle == kLeftAnkle ? 0 : 1] = angles[angles.size() / 2];
  }
  return ref;
}

RotationMeasure measure_rotation(const PoseEditor& pose, int joint, Direction dir, const MeasureReference& ref) {
  RotationMeasure m;
  switch (joint) {
    case kLeftKnee:
    case kRightKnee:
    case kLeftElbow:
    case kRightElbow:
      m.value = bend_of(pose, joint);
      m.limit = hinge_limit(joint, dir);
      return m;
    case kLeftHip:
    case kRightHip:
    case kLeftShoulder:
    case kRightShoulder: {
      // The elevation in the movement's plane where it is defined (the edit moves it), else the
      // angle between the bone and the limit direction.
      if (plane_elevation(pose, joint, dir, &m.value)) {
        m.limit = plane_limit(joint, dir);
        return m;
      }
      const Vec3 bone = (pose.position(child_of(joint)) - pose.position(joint)).normalized();
      const Vec3 local = body_frame(pose, joint).conjugate() * bone;
      m.value = rad_to_deg(std::acos(std::clamp(local.dot(limit_direction(joint, dir)), -1.0, 1.0)));
      m.limit = 0;
      return m;
    }
    case kLeftAnkle:
    case kRightAnkle:
      m.value = ankle_flexion(pose, joint, ref);
      m.limit = dir == Direction::kFlex ? 20 : -50;
      return m;
    case kPelvis:
      m.value = trunk_pitch(pose);
      m.limit = dir == Direction::kFlex ? 90 : -30;
      return m;
    case kHead:
      m.value = head_pitch(pose);
      m.limit = dir == Direction::kFlex ? 55 : -50;
      return m;
    default:
      return m;
  }
}

RotationMeasure apply_rotation(PoseEditor* pose, int joint, Direction dir, double fraction,
                               const MeasureReference& ref) {
  const RotationMeasure before = measure_rotation(*pose, joint, dir, ref);
  switch (joint) {
    case kLeftKnee:
    case kRightKnee:
    case kLeftElbow:
    case kRightElbow: {
      const int upper = kParents[static_cast<size_t>(joint)];
      const Vec3 u = pose->position(joint) - pose->position(upper);
      const Vec3 l = pose->position(child_of(joint)) - pose->position(joint);
      Vec3 axis = default_hinge_axis(*pose, joint);
      const Vec3 plane = u.cross(l);
      if (std::fabs(before.value) > 15.0 && plane.norm() > 1e-9)
        axis = plane.normalized() * (before.value < 0 ? -1 : 1);
      const double delta = fraction * (before.limit - before.value);
      pose->rotate_world(joint, Quat(Eigen::AngleAxisd(deg_to_rad(delta), axis.normalized())));
      break;
    }
    case kLeftHip:
    case kRightHip:
    case kLeftShoulder:
    case kRightShoulder: {
      if (rotate_in_plane(pose, joint, dir, fraction)) break;
      const Quat frame = body_frame(*pose, joint);
      const Vec3 bone = (pose->position(child_of(joint)) - pose->position(joint)).normalized();
      const Vec3 goal = frame * limit_direction(joint, dir);
      Vec3 axis = bone.cross(goal);
      if (axis.norm() < 1e-9) {
        if (bone.dot(goal) > 0) break;  // already at the limit
        axis = frame * Vec3::UnitZ();
      }
      const double angle = std::atan2(bone.cross(goal).norm(), bone.dot(goal));
      pose->rotate_world(joint, Quat(Eigen::AngleAxisd(fraction * angle, axis.normalized())));
      break;
    }
    case kLeftAnkle:
    case kRightAnkle: {
      // In the plane of shin and foot: turning the foot toward the shin flexes it.
      const Vec3 shin = pose->position(kParents[static_cast<size_t>(joint)]) - pose->position(joint);
      const Vec3 foot = pose->position(toe_of(joint)) - pose->position(joint);
      Vec3 axis = foot.cross(shin);
      if (axis.norm() < 1e-9) axis = -(pose->parent_rotation(joint) * Vec3::UnitX());
      const double delta = deg_to_rad(fraction * (before.limit - before.value));
      pose->rotate_world(joint, Quat(Eigen::AngleAxisd(delta, axis.normalized())));
      break;
    }
    case kPelvis: {
      const double delta = deg_to_rad(fraction * (before.limit - before.value));
      const Vec3 axis = pose->world_rotation(kPelvis) * Vec3::UnitX();
      // Spread over the spine so the back curves; the neck keeps its world orientation change.
      pose->rotate_world(kSpine1, Quat(Eigen::AngleAxisd(0.4 * delta, axis)));
      pose->rotate_world(kSpine2, Quat(Eigen::AngleAxisd(0.3 * delta, axis)));
      pose->rotate_world(kSpine3, Quat(Eigen::AngleAxisd(0.3 * delta, axis)));
      // Correct the remainder (the trunk vector starts below spine2 and spine3).
      const double rest = deg_to_rad(before.value + fraction * (before.limit - before.value) - trunk_pitch(*pose));
      pose->rotate_world(kSpine1, Quat(Eigen::AngleAxisd(rest, axis)));
      break;
    }
    case kHead: {
      const double delta = deg_to_rad(fraction * (before.limit - before.value));
      const Vec3 axis = pose->world_rotation(kSpine3) * Vec3::UnitX();
      pose->rotate_world(kNeck, Quat(Eigen::AngleAxisd(0.5 * delta, axis)));
      pose->rotate_world(kHead, Quat(Eigen::AngleAxisd(0.5 * delta, axis)));
      break;
    }
    default:
      break;
  }
  return measure_rotation(*pose, joint, dir, ref);
}

}  // namespace meo
