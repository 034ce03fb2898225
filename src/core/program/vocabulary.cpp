#include "meo/core/program/vocabulary.hpp"

#include <algorithm>
#include <cstdint>
#include <initializer_list>

#include "meo/core/program/typed_program.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo::program {
namespace {

// The one table of each kind of word (docs/ARCHITECTURE.md, "Typed programs"): the validator's word
// lists below and the typed program's enums (typed_program.hpp) are both read from these.
template <class E>
struct Entry {
  const char* word;
  E value;
};

const std::vector<Entry<Direction>>& direction_table() {
  static const std::vector<Entry<Direction>> t = {{"flex", Direction::kFlex},
                                                  {"extend", Direction::kExtend},
                                                  {"abduct", Direction::kAbduct},
                                                  {"adduct", Direction::kAdduct},
                                                  {"up", Direction::kUp},
                                                  {"down", Direction::kDown},
                                                  {"forward", Direction::kForward},
                                                  {"backward", Direction::kBackward},
                                                  {"outward", Direction::kOutward},
                                                  {"inward", Direction::kInward},
                                                  {"towards", Direction::kTowards},
                                                  {"away", Direction::kAway},
                                                  {"above", Direction::kAbove},
                                                  {"below", Direction::kBelow},
                                                  {"in_front", Direction::kInFront},
                                                  {"behind", Direction::kBehind},
                                                  {"contact", Direction::kContact},
                                                  {"next_to", Direction::kNextTo}};
  return t;
}

const std::vector<Entry<Amount>>& amount_table() {
  static const std::vector<Entry<Amount>> t = {
      {"slightly", Amount::kSlightly}, {"normal", Amount::kNormal}, {"a_lot", Amount::kALot}};
  return t;
}

const std::vector<Entry<Speed>>& speed_table() {
  static const std::vector<Entry<Speed>> t = {{"fast", Speed::kFast}, {"slow", Speed::kSlow}, {"pause", Speed::kPause}};
  return t;
}

// Global moments first, then joint moments (global_moments() / joint_moments() split it there).
const std::vector<Entry<Moment>>& moment_table() {
  static const std::vector<Entry<Moment>> t = {{"start_of_motion", Moment::kStartOfMotion},
                                               {"middle_of_motion", Moment::kMiddleOfMotion},
                                               {"end_of_motion", Moment::kEndOfMotion},
                                               {"entire_motion", Moment::kEntireMotion},
                                               {"highest", Moment::kHighest},
                                               {"lowest", Moment::kLowest},
                                               {"midrange_height", Moment::kMidrangeHeight},
                                               {"furthest_from_body", Moment::kFurthestFromBody},
                                               {"closest_to_body", Moment::kClosestToBody},
                                               {"touches_ground", Moment::kTouchesGround},
                                               {"leaves_ground", Moment::kLeavesGround}};
  return t;
}

const std::vector<Entry<TargetKind>>& target_table() {
  static const std::vector<Entry<TargetKind>> t = {{"ground", TargetKind::kGround}, {"in_place", TargetKind::kInPlace}};
  return t;
}

// MEO joint names and the canonical joints they stand for, in the order joint_names() lists them.
const std::vector<Entry<int>>& joint_table() {
  using namespace canonical;
  static const std::vector<Entry<int>> t = {{"waist", kPelvis},
                                            {"head", kHead},
                                            {"chest", kSpine3},
                                            {"left_shoulder", kLeftShoulder},
                                            {"right_shoulder", kRightShoulder},
                                            {"left_elbow", kLeftElbow},
                                            {"right_elbow", kRightElbow},
                                            {"left_hand", kLeftWrist},
                                            {"right_hand", kRightWrist},
                                            {"left_hip", kLeftHip},
                                            {"right_hip", kRightHip},
                                            {"left_knee", kLeftKnee},
                                            {"right_knee", kRightKnee},
                                            {"left_foot", kLeftAnkle},
                                            {"right_foot", kRightAnkle}};
  return t;
}

template <class E>
const char* word_in(const std::vector<Entry<E>>& table, E value) {
  for (const Entry<E>& e : table) {
    if (e.value == value) return e.word;
  }
  return "";
}

template <class E>
std::optional<E> value_in(const std::vector<Entry<E>>& table, const std::string& word) {
  for (const Entry<E>& e : table) {
    if (word == e.word) return e.value;
  }
  return std::nullopt;
}

template <class E>
std::vector<std::string> all_words(const std::vector<Entry<E>>& table, size_t from = 0, size_t to = SIZE_MAX) {
  std::vector<std::string> out;
  for (size_t i = from; i < table.size() && i < to; ++i) out.push_back(table[i].word);
  return out;
}

std::vector<std::string> words(std::initializer_list<Direction> dirs) {
  std::vector<std::string> out;
  for (Direction d : dirs) out.push_back(word(d));
  return out;
}

}  // namespace

const char* word(Direction d) { return word_in(direction_table(), d); }
const char* word(Amount a) { return word_in(amount_table(), a); }
const char* word(Speed s) { return word_in(speed_table(), s); }
const char* word(Moment m) { return word_in(moment_table(), m); }
const char* word(TargetKind t) { return word_in(target_table(), t); }
const char* joint_word(int canonical_joint) {
  return canonical_joint < 0 ? "" : word_in(joint_table(), canonical_joint);
}
std::optional<Direction> direction_of(const std::string& w) { return value_in(direction_table(), w); }
std::optional<Amount> amount_of(const std::string& w) { return value_in(amount_table(), w); }
std::optional<Speed> speed_of(const std::string& w) { return value_in(speed_table(), w); }
std::optional<Moment> moment_of(const std::string& w) { return value_in(moment_table(), w); }
std::optional<TargetKind> target_kind_of(const std::string& w) { return value_in(target_table(), w); }

const std::vector<std::string>& joint_names() {
  static const std::vector<std::string> names = all_words(joint_table());
  return names;
}

const std::vector<std::string>& editable_joints(OpKind kind) {
  static const std::vector<std::string> rotating = {"waist",      "head",        "left_shoulder", "right_shoulder",
                                                    "left_elbow", "right_elbow", "left_hip",      "right_hip",
                                                    "left_knee",  "right_knee",  "left_foot",     "right_foot"};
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
        return words({Direction::kFlex, Direction::kExtend, Direction::kAbduct, Direction::kAdduct});
      }
      return words({Direction::kFlex, Direction::kExtend});
    case OpKind::kTranslate:
      if (joint == "waist") return words({Direction::kUp, Direction::kDown, Direction::kForward, Direction::kBackward});
      return words({Direction::kUp, Direction::kDown, Direction::kForward, Direction::kBackward, Direction::kOutward,
                    Direction::kInward});
    case OpKind::kRelativeTranslate:
      if (joint == "waist")
        return words({Direction::kTowards, Direction::kAway, Direction::kAbove, Direction::kBelow, Direction::kInFront,
                      Direction::kBehind});
      return words({Direction::kTowards, Direction::kAway, Direction::kAbove, Direction::kBelow, Direction::kInFront,
                    Direction::kBehind, Direction::kContact, Direction::kNextTo});
    case OpKind::kFixJoint:
    case OpKind::kChangeSpeed:
      return {};
  }
  return {};
}

std::vector<std::string> targets_for(OpKind kind) {
  std::vector<std::string> out = joint_names();
  if (kind == OpKind::kRelativeTranslate || kind == OpKind::kFixJoint) out.push_back(word(TargetKind::kGround));
  if (kind == OpKind::kFixJoint) out.push_back(word(TargetKind::kInPlace));
  return out;
}

const std::vector<std::string>& speeds() {
  static const std::vector<std::string> s = all_words(speed_table());
  return s;
}

const std::vector<std::string>& amounts() {
  static const std::vector<std::string> a = all_words(amount_table());
  return a;
}

const std::vector<std::string>& global_moments() {
  static const std::vector<std::string> m = all_words(moment_table(), 0, 4);
  return m;
}

const std::vector<std::string>& joint_moments() {
  static const std::vector<std::string> m = all_words(moment_table(), 4);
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

int canonical_joint(const std::string& j) { return value_in(joint_table(), j).value_or(-1); }

}  // namespace meo::program
