#include "meo/core/program/vocabulary.hpp"

#include <algorithm>

#include "meo/core/rig/canonical_body.hpp"

namespace meo::program {
const std::vector<std::string>& joint_names() {
  static const std::vector<std::string> names = {"waist",          "head",       "chest",       "left_shoulder",
                                                 "right_shoulder", "left_elbow", "right_elbow", "left_hand",
                                                 "right_hand",     "left_hip",   "right_hip",   "left_knee",
                                                 "right_knee",     "left_foot",  "right_foot"};
  return names;
}

const std::vector<std::string>& editable_joints(OpKind kind) {
  static const std::vector<std::string> rotating = {"waist",      "head",        "left_shoulder", "right_shoulder",
                                                    "left_elbow", "right_elbow", "left_hip",      "right_hip",
                                                    "left_knee",  "right_knee"};
  static const std::vector<std::string> moving = {"left_hand", "right_hand", "left_foot", "right_foot", "waist"};
  static const std::vector<std::string> none;
  switch (kind) {
    case OpKind::kRotate:
      return rotating;
    case OpKind::kTranslate:
    case OpKind::kRelativeTranslate:
    case OpKind::kFixJoint:
      return moving;
    case OpKind::kChangeSpeed:
      return none;
  }
  return none;
}

std::vector<std::string> directions_for(OpKind kind, const std::string& joint) {
  switch (kind) {
    case OpKind::kRotate:
      if (joint.find("shoulder") != std::string::npos || joint.find("hip") != std::string::npos) {
        return {"flex", "extend", "abduct", "adduct"};
      }
      return {"flex", "extend"};
    case OpKind::kTranslate:
      if (joint == "waist") return {"up", "down", "forward", "backward"};
      return {"up", "down", "forward", "backward", "outward", "inward"};
    case OpKind::kRelativeTranslate:
      if (joint == "waist") return {"towards", "away", "above", "below", "in_front", "behind"};
      return {"towards", "away", "above", "below", "in_front", "behind", "contact", "next_to"};
    case OpKind::kFixJoint:
    case OpKind::kChangeSpeed:
      return {};
  }
  return {};
}

std::vector<std::string> targets_for(OpKind kind) {
  std::vector<std::string> out = joint_names();
  if (kind == OpKind::kRelativeTranslate || kind == OpKind::kFixJoint) out.push_back("ground");
  if (kind == OpKind::kFixJoint) out.push_back("in_place");
  return out;
}

const std::vector<std::string>& speeds() {
  static const std::vector<std::string> s = {"fast", "slow", "pause"};
  return s;
}

const std::vector<std::string>& amounts() {
  static const std::vector<std::string> a = {"slightly", "normal", "a_lot"};
  return a;
}

const std::vector<std::string>& global_moments() {
  static const std::vector<std::string> m = {"start_of_motion", "middle_of_motion", "end_of_motion", "entire_motion"};
  return m;
}

const std::vector<std::string>& joint_moments() {
  static const std::vector<std::string> m = {
      "highest",         "lowest",         "midrange_height", "furthest_from_body",
      "closest_to_body", "touches_ground", "leaves_ground"};
  return m;
}

bool contains(const std::vector<std::string>& list, const std::string& word) {
  return std::find(list.begin(), list.end(), word) != list.end();
}

std::string join_words(const std::vector<std::string>& words) {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += (i + 1 == words.size()) ? " or " : ", ";
    out += words[i];
  }
  return out;
}

int canonical_joint(const std::string& j) {
  using namespace canonical;
  if (j == "waist") return kPelvis;
  if (j == "head") return kHead;
  if (j == "chest") return kSpine3;
  if (j == "left_shoulder") return kLeftShoulder;
  if (j == "right_shoulder") return kRightShoulder;
  if (j == "left_elbow") return kLeftElbow;
  if (j == "right_elbow") return kRightElbow;
  if (j == "left_hand") return kLeftWrist;
  if (j == "right_hand") return kRightWrist;
  if (j == "left_hip") return kLeftHip;
  if (j == "right_hip") return kRightHip;
  if (j == "left_knee") return kLeftKnee;
  if (j == "right_knee") return kRightKnee;
  if (j == "left_foot") return kLeftAnkle;
  if (j == "right_foot") return kRightAnkle;
  return -1;
}

}  // namespace meo::program
