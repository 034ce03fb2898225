// The motion's own extremes (notes_extremes.hpp; docs/NATURAL_LANGUAGE.md, "Phases of the motion").
#include "notes_extremes.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <vector>

#include "meo/core/program/vocabulary.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "nlp/nlp.hpp"
#include "rule_reader.hpp"
#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

bool starts_with(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

// A take longer than this (seconds) is many movements (a dance, a sequence): no one of its extremes is
// the one a note means.
constexpr double kShortTake = 8.0;

// How far a joint of this kind must travel for its extreme to be one the note can mean (metres at
// a 1.75 m body): a limb's end moves much more than the trunk in any deliberate movement.
double least_travel(const std::string& joint) {
  if (joint == "waist") return 0.10;
  if (joint == "head" || joint == "chest") return 0.15;
  return 0.20;
}

// The joint's value per frame, signed so that the moment is the largest value.
std::vector<double> series(const MotionAnalysis& an, int j, const std::string& moment) {
  std::vector<double> v(static_cast<size_t>(an.frame_count()));
  for (int f = 0; f < an.frame_count(); ++f) {
    const double x = moment == "furthest_from_body" ? an.distance_from_body(f, j) : an.height_of(f, j);
    v[static_cast<size_t>(f)] = moment == "lowest" ? -x : x;
  }
  return v;
}

}  // namespace

bool asks_degree(const std::vector<std::string>& said) {
  for (const std::string& x : said) {
    if (x == "more" || x == "less" || x == "too" || x == "enough" || x == "extra" || x == "further" || x == "farther" ||
        x == "barely" || x == "hardly" || x == "full" || x == "fully")
      return true;  // (the irregular comparatives of "far"; "barely any bend": too little; "full stretch")
    // A comparative ("lower", "deeper", "wider"): WordNet's morphy reads it as another adjective.
    if (x.size() < 5 || x.compare(x.size() - 2, 2, "er") != 0) continue;
    for (const std::string& b : nlp::base_forms(x, nlp::Pos::kAdj))
      if (b != x) return true;
  }
  return false;
}

std::optional<MotionExtreme> distinct_extreme(const MotionAnalysis& an, const std::string& joint,
                                              const std::string& moment) {
  const int j = program::canonical_joint(joint);
  const int n = an.frame_count();
  if (j < 0 || n < 10 || (moment != "highest" && moment != "lowest" && moment != "furthest_from_body"))
    return std::nullopt;
  const std::vector<double> v = series(an, j, moment);
  const auto peak = std::max_element(v.begin(), v.end());
  const int frame = static_cast<int>(peak - v.begin());
  const double travel = *peak - *std::min_element(v.begin(), v.end());
  if (travel < least_travel(joint) * an.body().scale) return std::nullopt;
  // One excursion, not a cycle: count the separate runs near the peak (within 30% of the travel),
  // a run ending only when the joint falls back past half the travel.
  int runs = 0;
  bool in_run = false;
  for (double x : v) {
    if (!in_run && x >= *peak - 0.3 * travel) {
      in_run = true;
      ++runs;
    } else if (in_run && x < *peak - 0.5 * travel) {
      in_run = false;
    }
  }
  // A clip that starts at (or near) its extreme has no movement there to deepen; one that ends there
  // (a raise held at its top) does.
  if (runs > 2 || v.front() >= *peak - 0.3 * travel) return std::nullopt;
  // A long take (a dance, a sequence) is many movements: one of its extremes is no more the one
  // meant than any other.
  if (n > kShortTake * an.fps()) return std::nullopt;
  return MotionExtreme{joint, moment, frame, travel, *peak - v.front()};
}

std::optional<MotionExtreme> extreme_of_op(const MotionAnalysis& an, const program::Op& op, bool less) {
  using program::OpKind;
  const std::string& j = op.joint;
  // "less lean back", "don't lift it so high": the op undoes how far the motion goes, so the extreme
  // it acts at is the one of the opposite direction.
  static const std::pair<const char*, const char*> kOpposite[] = {
      {"up", "down"}, {"forward", "backward"}, {"outward", "inward"}, {"flex", "extend"}, {"abduct", "adduct"}};
  std::string d = op.direction;
  for (const auto& [a, b] : kOpposite)
    if (less && (d == a || d == b)) {
      d = d == a ? b : a;
      break;
    }
  const std::string side = starts_with(j, "left_") ? "left_" : starts_with(j, "right_") ? "right_" : "";
  std::string joint, moment;
  if (op.kind == OpKind::kTranslate) {
    joint = j;
    moment = d == "up"                            ? "highest"
             : d == "down"                        ? "lowest"
             : (d == "forward" || d == "outward") ? "furthest_from_body"
                                                  : "";
  } else if (op.kind == OpKind::kRotate) {
    const bool raise = d == "flex" || d == "abduct";
    if (j == side + "shoulder" && raise) joint = side + "hand", moment = "highest";
    if (j == side + "hip" && d != "adduct") joint = side + "foot", moment = "highest";
    if (j == side + "elbow" && d == "extend") joint = side + "hand", moment = "furthest_from_body";
    if (j == side + "foot") joint = side + "foot", moment = "highest";
    if (j == side + "knee" && d == "flex") joint = "waist", moment = "lowest";
    if (j == side + "knee" && d == "extend") joint = side + "foot", moment = "highest";  // the lifted leg
    if ((j == "waist" || j == "head") && d == "flex") joint = "head", moment = "lowest";
  }
  if (joint.empty() || moment.empty()) return std::nullopt;
  auto e = distinct_extreme(an, joint, moment);
  // An arm or leg raised to the side also reaches out: a gesture that shows the way peaks at its
  // furthest reach, not its height.
  const bool sideways = op.kind == OpKind::kRotate && d == "abduct" && (j == side + "shoulder" || j == side + "hip");
  if (!e && sideways) e = distinct_extreme(an, joint, "furthest_from_body");
  // The trunk folding (a bow) drops the head far more than the waist; a head that drops with the
  // waist (a hop's landing, a crouch) is no fold to deepen.
  if (e && joint == "head") {
    const auto waist = distinct_extreme(an, "waist", "lowest");
    if (waist && e->travel < 1.8 * waist->travel) return std::nullopt;
  }
  return e;
}

std::optional<MotionExtreme> clip_extreme(const MotionAnalysis& an, bool top) {
  const auto best_of = [&](std::initializer_list<const char*> joints, const std::string& moment) {
    std::optional<MotionExtreme> best;
    for (const char* j : joints)
      if (auto e = distinct_extreme(an, j, moment); e && (!best || e->travel > best->travel)) best = e;
    return best;
  };
  if (!top) {
    const auto head = distinct_extreme(an, "head", "lowest"), waist = distinct_extreme(an, "waist", "lowest");
    if (head && (!waist || head->travel >= 1.8 * waist->travel)) return head;  // a bow: the trunk folds
    if (waist) return waist;
    return best_of({"left_hand", "right_hand"}, "lowest");
  }
  // Off the ground at the waist's highest: a leap, whose top is the body's, however the limbs go.
  auto waist = an.moment_frame(canonical::kPelvis, "highest");
  if (waist.ok() && !an.in_contact(*waist, canonical::kLeftAnkle) && !an.in_contact(*waist, canonical::kRightAnkle)) {
    std::vector<double> h(static_cast<size_t>(an.frame_count()));
    for (int f = 0; f < an.frame_count(); ++f) h[static_cast<size_t>(f)] = an.height_of(f, canonical::kPelvis);
    std::nth_element(h.begin(), h.begin() + static_cast<long>(h.size() / 2), h.end());
    const double rise = an.height_of(*waist, canonical::kPelvis) - h[h.size() / 2];
    if (rise >= least_travel("waist") * an.body().scale)
      return MotionExtreme{"waist", "highest", *waist, rise,
                           an.height_of(*waist, canonical::kPelvis) - an.height_of(0, canonical::kPelvis)};
  }
  return best_of({"left_hand", "right_hand", "left_foot", "right_foot"}, "highest");
}

std::string clip_phase_notes(const Motion& motion, double body_height) {
  if (motion.frame_count() > kShortTake * motion.fps())
    return "# The motion is a long take: it has no one top or bottom for \"higher\" or \"deeper\" with no time.\n";
  const MotionAnalysis an(motion, body_height);
  std::string found;
  for (const char* j : {"waist", "head", "left_hand", "right_hand", "left_foot", "right_foot"})
    for (const char* m : {"highest", "lowest", "furthest_from_body"}) {
      const auto e = distinct_extreme(an, j, m);
      if (!e) continue;
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s%s %s (frame %d, %.2f m past its usual place)", found.empty() ? "" : "; ", j, m,
                    e->frame, e->travel);
      found += buf;
    }
  if (found.empty())
    return "# The motion has no one distinct extreme (a cycle such as a walk, or a long take): \"higher\" or "
           "\"deeper\" with no time is the whole motion.\n";
  std::string out =
      "# The motion's distinct extremes, where \"higher\", \"deeper\", \"wider\" with no time are placed: " + found +
      ".\n";
  const auto top = clip_extreme(an, true), bottom = clip_extreme(an, false);
  if (top) out += "# Its top (\"at the top\"): when_joint(\"" + top->joint + "\", \"" + top->moment + "\").\n";
  if (bottom)
    out += "# Its bottom (\"at the bottom\"): when_joint(\"" + bottom->joint + "\", \"" + bottom->moment + "\").\n";
  return out;
}

std::optional<Translation> read_bare_degree(const TranslationRequest& req) {
  const Words w = tokenize(req.instruction);
  int top = -1;  // 1: the clip's top, 0: its bottom
  Words degree;  // "a bit", "much": kept for the reading
  for (const std::string& x : w) {
    if (is_one_of(x, {"higher", "bigger", "taller", "up"})) {
      if (top == 0) return std::nullopt;
      top = 1;
    } else if (is_one_of(x, {"deeper", "lower", "down"})) {
      if (top == 1) return std::nullopt;
      top = 0;
    } else if (is_one_of(x, {"a", "bit", "little", "lot", "much", "way", "even", "slightly", "tad"})) {
      degree.push_back(x);
    } else if (!is_one_of(x, {"go",    "get",    "make", "it",   "the",  "motion", "movement", "whole",
                              "thing", "please", "pls",  "more", "much", "",       "!",        ",",
                              ".",     "and",    "lets", "try",  "can",  "you",    "we"})) {
      return std::nullopt;  // a word that says more than a bare degree
    }
  }
  if (top < 0) return std::nullopt;
  const int from = req.from >= 0 ? req.from : req.session->motion_count() - 1;
  const Motion& motion = req.session->motion(from);
  if (motion.frame_count() > kShortTake * motion.fps()) return std::nullopt;
  const MotionAnalysis an(motion, req.session->body_height());
  // The clip's main excursion, its top or its bottom, whichever travels further: "deeper" in a bow
  // deepens it, "higher" makes it less deep, "lower" on a raise is less of its top.
  const auto up = clip_extreme(an, true), down = clip_extreme(an, false);
  if (!up && !down) return std::nullopt;
  // (each measured against the travel that counts for its joint: the trunk moves less than a hand)
  const auto salience = [](const MotionExtreme& x) { return x.from_start / least_travel(x.joint); };
  const bool main_top = up && (!down || salience(*up) >= salience(*down));
  const auto e = main_top ? up : down;
  const bool against = main_top != (top == 1);
  // The change at that extreme, in the grammar's words.
  const std::string limb = e->joint.find('_') == std::string::npos
                               ? e->joint
                               : e->joint.substr(0, e->joint.find('_')) + " " + e->joint.substr(e->joint.find('_') + 1);
  std::string phrase;
  if (e->joint == "head")
    phrase = against ? "dont lean forward so much" : "bend further at the waist";
  else if (e->joint == "waist")
    phrase =
        top == 1 ? (against ? "the hips higher" : "jump higher") : (against ? "dont jump so high" : "lower the hips");
  else
    phrase = "the " + limb + (top == 1 ? " higher" : " lower");
  for (const std::string& d : degree) phrase += " " + d;
  TranslationRequest r = req;
  r.instruction = phrase;
  Reader reader(r);
  auto t = reader.read();
  if (!t.ok() || t->kind != Translation::Kind::kProgram) return std::nullopt;
  const std::string why = "read \"" + req.instruction + "\" as \"" + phrase + "\": the note names no part, and the " +
                          ((top == 1) != against ? "top" : "bottom") + " of motion_" + std::to_string(from) +
                          " is the " + e->joint + " " + e->moment + " (frame " + std::to_string(e->frame) + ")";
  t->assumptions.insert(t->assumptions.begin(), why);
  t->message += "; " + why;
  return *t;
}

// "crouch lower", "the leg higher", "go deeper" where the context names no movement: a change of how
// far the motion goes happens where the motion already goes furthest that way, read from the clip,
// with the usual blend around it; a change against it ("the hand lower" on a raise) at that extreme too. Every op must
// have such an extreme; a pair of sides takes the one that travels further.
bool Reader::place_at_motion_extreme(std::vector<program::Op>* ops, bool less) {
  if (ops->empty() || !short_take()) return false;
  const MotionAnalysis& an = analysis();
  std::optional<MotionExtreme> at;
  for (const program::Op& o : *ops) {
    if (o.kind != program::OpKind::kRotate && o.kind != program::OpKind::kTranslate) return false;
    if (o.time.fn != program::TimeFn::kGlobalMoment || o.time.moment != "entire_motion" || o.end) return false;
    // Against the motion's way ("the hand lower" on a raise, "hips higher" in a crouch): less of its
    // excursion, at the same extreme.
    // (a translation only: "less bend in the knees" is a posture, not a place against the motion)
    auto e = extreme_of_op(an, o, less);
    if (!e && o.kind == program::OpKind::kTranslate) e = extreme_of_op(an, o, !less);
    if (!e) return false;
    if (!at || e->travel > at->travel) at = e;
  }
  for (program::Op& o : *ops) o.time = joint_time(program::TimeFn::kWhenJoint, at->joint, at->moment);
  placed_ = ops->front().time;
  notes_.push_back("the change is where motion_" + std::to_string(latest_) + " already goes furthest that way (" +
                   at->joint + " " + at->moment + ", frame " + std::to_string(at->frame) + ")");
  return true;
}

// "the hand has to actually touch the ground", "get the sword down to the floor": a hand or foot sent
// to the ground with no time reaches it where the motion already takes it lowest, for the 0.4 s
// around it, not the whole clip.
bool Reader::place_ground_reach(std::vector<program::Op>* ops) {
  if (ops->empty() || !short_take()) return false;
  const MotionAnalysis& an = analysis();
  std::optional<MotionExtreme> at;
  for (const program::Op& o : *ops) {
    if (o.kind != program::OpKind::kRelativeTranslate || o.target != "ground" ||
        (o.direction != "contact" && o.direction != "towards") || o.time.fn != program::TimeFn::kGlobalMoment ||
        o.time.moment != "entire_motion" || o.end)
      return false;
    at = distinct_extreme(an, o.joint, "lowest");
    if (!at) return false;
  }
  for (program::Op& o : *ops) {
    const When keep = when_;
    when_ = When{};
    when_.kind = When::kJoint;
    when_.fn = program::TimeFn::kAsJoint;
    when_.joint = o.joint;
    when_.moment = "lowest";
    const Status st = interval(&o.time, &o.end, Action::kNone);
    when_ = keep;
    if (!st.ok()) return false;
  }
  notes_.push_back("the " + at->joint + " reaches the ground where motion_" + std::to_string(latest_) +
                   " takes it lowest (frame " + std::to_string(at->frame) + ")");
  return true;
}

// "on the contact", "at the plant", "more give on impact": the landing of a leap, the first foot down
// after both were off the ground (landing_time(), rule_motion_times.cpp), with its preposition taken
// out. A strike's contact ("extended on contact" of a punch) is its reach, left to the action's moment.
bool Reader::read_landing_phrase(Words* w, When* wh) {
  Words& x = *w;
  if (first_action(raw_) == Action::kPunch || main_move(req_.context) == Move::kPunch) return false;
  for (size_t i = 1; i < x.size(); ++i) {
    if (!is_one_of(x[i], {"contact", "plant", "impact", "touchdown", "settle"}) ||
        !is_one_of(x[i - 1], {"the", "on", "at", "upon"}) || (i + 1 < x.size() && x[i + 1] == "with"))
      continue;
    const auto t = landing_time();
    if (!t) return false;
    size_t from = i;
    if (from > 0 && x[from - 1] == "the") --from;
    if (from > 0 && is_one_of(x[from - 1], {"on", "at", "during", "in", "for", "upon"})) --from;
    *wh = *t;
    x.erase(x.begin() + static_cast<long>(from), x.begin() + static_cast<long>(i + 1));
    return true;
  }
  return false;
}

// "going down", "as he comes back up": the way down or up, said with the movement's own verb, is
// rewritten as "the way down" for read_phase_time().
void spell_the_way(Words* w) {
  Words& x = *w;
  for (size_t i = 0; i + 1 < x.size(); ++i) {
    // ("come up out of it quicker": the way up, said as an order)
    if (!is_one_of(x[i], {"going", "coming", "heading", "dropping", "rising", "come", "comes"}) ||
        !is_one_of(x[i + 1], {"up", "down"}) || (i > 0 && is_one_of(x[i - 1], {"keep", "keeps", "is", "are", "the"})))
      continue;
    x[i] = "way";
    x.insert(x.begin() + static_cast<long>(i), "the");
    ++i;
  }
}

const MotionAnalysis& Reader::analysis() {
  if (!analysis_) analysis_ = std::make_shared<const MotionAnalysis>(s_.motion(latest_), s_.body_height());
  return *analysis_;
}

bool Reader::short_take() const {
  const Motion& m = s_.motion(latest_);
  return m.frame_count() <= kShortTake * m.fps();
}

std::optional<When> Reader::clip_phase(bool top) {
  if (!short_take()) return std::nullopt;
  const MotionAnalysis& an = analysis();
  const auto e = clip_extreme(an, top);
  if (!e) return std::nullopt;
  When wh;
  wh.kind = When::kJoint;
  wh.fn = program::TimeFn::kWhenJoint;
  wh.joint = e->joint;
  wh.moment = e->moment;
  const std::string note = std::string("the ") + (top ? "top" : "bottom") + " of the motion is the " + e->joint + " " +
                           e->moment + " (frame " + std::to_string(e->frame) + " of motion_" + std::to_string(latest_) +
                           "; the context names no movement)";
  if (std::find(notes_.begin(), notes_.end(), note) == notes_.end()) notes_.push_back(note);
  return wh;
}

}  // namespace meo::llm::detail
