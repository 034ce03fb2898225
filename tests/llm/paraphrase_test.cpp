// The paraphrase table (docs/NATURAL_LANGUAGE.md, "The paraphrase table"): instructions written by
// people who never saw the rule grammar, each translated by the rule translator on its clip (after
// its history, if any, has been edited in the same session) and compared with the essentials of the
// expected program. Train and holdout accuracy are printed by category; the test fails when the
// holdout accuracy is under 90%. Only train failures are printed: the holdout is never tuned on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "clips.hpp"
#include "meo/core/metrics/plausibility.hpp"
#include "meo/core/program/printer.hpp"
#include "meo/core/session/session.hpp"
#include "meo/llm/rule_translator.hpp"

namespace meo {
namespace {

struct Row {
  std::string id, category, clip, context, history, instruction, expected;
};

std::vector<std::string> split(const std::string& s, const std::string& sep) {
  std::vector<std::string> out;
  size_t a = 0;
  for (;;) {
    const size_t b = s.find(sep, a);
    out.push_back(s.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) return out;
    a = b + sep.size();
  }
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(' ');
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(' ') - a + 1);
}

std::vector<Row> read_rows(const std::string& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << "cannot read " << file;
  std::vector<Row> rows;
  std::string line;
  std::getline(in, line);  // header
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const auto f = split(line, "\t");
    if (f.size() != 7) {
      ADD_FAILURE() << file << " line " << n << ": " << f.size() << " fields, expected 7";
      continue;
    }
    rows.push_back({f[0], f[1], f[2], f[3], f[4], f[5], f[6]});
  }
  return rows;
}

// ---- the expected essentials --------------------------------------------------------------

bool one_of(const std::string& pattern, const std::string& value) {
  if (pattern == "*") return true;
  for (const auto& alt : split(pattern, "|"))
    if (alt == value) return true;
  return false;
}

// Does time expression `t` (a single time) say what `spec` says?
bool time_is(const std::string& spec, const program::TimeExpr& t) {
  using program::TimeFn;
  const auto parts = split(spec, ":");
  if (spec == "start")
    return (t.fn == TimeFn::kGlobalMoment && t.moment == "start_of_motion") ||
           (t.fn == TimeFn::kAtFrame && t.frame == 0);
  if (spec == "middle") return t.fn == TimeFn::kGlobalMoment && t.moment == "middle_of_motion";
  if (spec == "end") return t.fn == TimeFn::kGlobalMoment && t.moment == "end_of_motion";
  if (spec == "entire") return t.fn == TimeFn::kGlobalMoment && t.moment == "entire_motion";
  if (spec == "playhead") return t.fn == TimeFn::kCurrentFrame;
  if (parts.size() == 2 && parts[0] == "frame") return t.fn == TimeFn::kAtFrame && std::to_string(t.frame) == parts[1];
  if (parts.size() == 3) {
    const bool fn = (parts[0] == "when" && (t.fn == TimeFn::kWhenJoint || t.fn == TimeFn::kAsJoint)) ||
                    (parts[0] == "before" && t.fn == TimeFn::kBeforeJoint) ||
                    (parts[0] == "after" && t.fn == TimeFn::kAfterJoint);
    return fn && t.joint == parts[1] && t.moment == parts[2];
  }
  return false;
}

// An interval op says `spec` when its span is that moment's span: "when X" is X or the 0.4 s
// around it, "end" the second half or the last frame, "entire" the whole clip.
bool interval_is(const std::string& spec, const program::Op& op) {
  const auto& s = op.time;
  const program::TimeExpr e = op.end ? *op.end : op.time;
  if (time_is(spec, s)) return true;
  const auto parts = split(spec, ":");
  if (spec == "entire") return time_is("start", s) && time_is("end", e);
  if (spec == "end") return time_is("end", e) && !time_is("start", s);
  if (spec == "start") return time_is("start", s);
  if (spec == "middle") return time_is("middle", e);
  if (parts.size() == 3 && parts[0] == "when") return time_is("before:" + parts[1] + ":" + parts[2], s);
  return false;
}

bool op_matches(const std::string& want, const program::Op& op) {
  std::istringstream in(want);
  std::vector<std::string> pos;
  std::map<std::string, std::string> keys;
  for (std::string w; in >> w;) {
    const size_t eq = w.find('=');
    if (eq == std::string::npos)
      pos.push_back(w);
    else
      keys[w.substr(0, eq)] = w.substr(eq + 1);
  }
  if (pos.size() < 3) return false;
  using program::OpKind;
  const std::string& kind = pos[0];
  bool ok = false;
  switch (op.kind) {
    case OpKind::kRotate:
      ok = kind == "rotate" && one_of(pos[1], op.joint) && one_of(pos[2], op.direction);
      break;
    case OpKind::kTranslate:
      ok = kind == "translate" && one_of(pos[1], op.joint) && one_of(pos[2], op.direction);
      break;
    case OpKind::kRelativeTranslate:
      ok = kind == "relative" && pos.size() >= 4 && one_of(pos[1], op.joint) && one_of(pos[2], op.target) &&
           one_of(pos[3], op.direction);
      break;
    case OpKind::kFixJoint:
      ok = kind == "fix" && one_of(pos[1], op.joint) && one_of(pos[2], op.target);
      break;
    case OpKind::kChangeSpeed:
      ok = kind == "speed" && one_of(pos[2], op.speed);
      break;
  }
  if (!ok) return false;
  // occ=: the occurrence of a repeated moment ("the second kick": occ=2, "every kick": occ=all);
  // without it the op must not pick one (docs/MEO_LANGUAGE.md, "Repeated moments").
  const std::string occ = keys.count("occ") ? keys["occ"] : "";
  if (op.time.occurrence != occ ||
      (op.end && op.end->fn != program::TimeFn::kGlobalMoment && op.end->occurrence != occ))
    return false;
  if (keys.count("amount") && !one_of(keys["amount"], op.amount)) return false;
  if (keys.count("time")) {
    bool any = false;
    for (const auto& alt : split(keys["time"], "|"))
      any = any || (program::is_interval_op(op.kind) ? interval_is(alt, op) : time_is(alt, op.time));
    if (!any) return false;
  }
  return true;
}

// Every expected op matched by a distinct actual op, and no op left over.
bool ops_match(const std::vector<std::string>& want, const std::vector<program::Op>& got) {
  if (want.size() != got.size()) return false;
  std::vector<bool> used(got.size(), false);
  std::function<bool(size_t)> go = [&](size_t i) {
    if (i == want.size()) return true;
    for (size_t j = 0; j < got.size(); ++j) {
      if (used[j] || !op_matches(want[i], got[j])) continue;
      used[j] = true;
      if (go(i + 1)) return true;
      used[j] = false;
    }
    return false;
  };
  return go(0);
}

bool matches(const std::string& expected, const Translation& t) {
  for (const auto& alt_raw : split(expected, " || ")) {
    const std::string alt = trim(alt_raw);
    if (alt == "refuse") {
      if (t.kind == Translation::Kind::kNotUnderstood) return true;
      continue;
    }
    if (alt == "restore") {
      if (t.kind == Translation::Kind::kRestore) return true;
      continue;
    }
    if (t.kind != Translation::Kind::kProgram) continue;
    std::vector<std::string> want;
    for (const auto& w : split(alt, ";"))
      if (!trim(w).empty()) want.push_back(trim(w));
    if (ops_match(want, t.program.ops)) return true;
  }
  return false;
}

// What is wrong with a translation that does not match, as the closest alternative says it: one of
// "refused", "an undo where an edit (or a refusal) was expected", "an edit where an undo (or a
// refusal) was expected", "how many ops", "the joint, side or direction", "the time", "the amount" or "the occurrence".
// The sealed tables print these counts and no row, to say where their failures lie.
std::string failure_kind(const std::string& expected, const Translation& t) {
  if (t.kind == Translation::Kind::kNotUnderstood) return "refused";
  int best = 0;  // 1: how many ops, 2: joint or direction, 3: time, 4: amount, 5: occurrence
  bool restore = false, edit = false;
  for (const auto& alt_raw : split(expected, " || ")) {
    const std::string alt = trim(alt_raw);
    if (alt == "refuse") continue;
    if (alt == "restore") {
      restore = true;
      continue;
    }
    edit = true;
    if (t.kind != Translation::Kind::kProgram) continue;
    // The expected ops keeping only the keys named (of time=, amount=, occ=).
    const auto keeping = [&](std::vector<std::string> keys) {
      std::vector<std::string> out;
      for (const auto& w : split(alt, ";")) {
        if (trim(w).empty()) continue;
        std::string kept;
        for (const auto& word : split(trim(w), " ")) {
          const size_t eq = word.find('=');
          if (eq == std::string::npos || std::find(keys.begin(), keys.end(), word.substr(0, eq)) != keys.end())
            kept += (kept.empty() ? "" : " ") + word;
        }
        out.push_back(kept);
      }
      return out;
    };
    if (keeping({}).size() != t.program.ops.size()) {
      best = std::max(best, 1);
      continue;
    }
    program::Program plain = t.program;  // its ops without occurrences, for the comparisons before occ=
    for (auto& op : plain.ops) {
      op.time.occurrence.clear();
      if (op.end) op.end->occurrence.clear();
    }
    if (!ops_match(keeping({}), plain.ops))
      best = std::max(best, 2);
    else if (!ops_match(keeping({"time"}), plain.ops))
      best = std::max(best, 3);
    else if (!ops_match(keeping({"time", "amount"}), plain.ops))
      best = std::max(best, 4);
    else
      best = std::max(best, 5);
  }
  if (t.kind == Translation::Kind::kRestore)
    return edit ? "an undo where an edit was expected" : "an undo where a refusal was expected";
  if (!edit) return restore ? "an edit where an undo was expected" : "an edit where a refusal was expected";
  static const char* const kKinds[] = {"",         "how many ops", "the joint, side or direction",
                                       "the time", "the amount",   "the occurrence"};
  return kKinds[best];
}

// ---- running the rows ---------------------------------------------------------------------

std::string describe(const Translation& t) {
  if (t.kind == Translation::Kind::kNotUnderstood) return "refused: " + t.message;
  if (t.kind == Translation::Kind::kRestore) return "restore motion_" + std::to_string(t.restore);
  std::string out;
  for (const auto& op : t.program.ops) out += (out.empty() ? "" : "; ") + program::print_op(op);
  return out;
}

const test::Clip& clip_for(const std::string& spec) {
  static std::map<std::string, std::unique_ptr<test::Clip>> cache;
  auto& slot = cache[spec];
  if (!slot) {
    const size_t at = spec.find('@');
    double a = 0, b = 0;
    if (at != std::string::npos) {
      const auto range = split(spec.substr(at + 1), "-");
      a = std::atof(range[0].c_str());
      b = std::atof(range[1].c_str());
    }
    slot = std::make_unique<test::Clip>(test::load_clip(spec, spec.substr(0, at), a, b));
  }
  return *slot;
}

struct Score {
  int right = 0, total = 0;
  std::map<std::string, int> failures;  // by failure_kind()
  int at_limit = 0;                     // Fidelity-Auto: passed edits with an op that passed mostly at a limit
  // The plausibility report (docs/ENGINE.md, "Plausibility") over the edits that ran: planted
  // foot-frames (those an instruction moves on purpose left out) and those lost, edits with a foot
  // more than 2 cm through the floor (and the deepest), and passes that are also plausible (the
  // plausibility rule).
  int planted = 0, lost = 0, penetrating = 0, plausible_right = 0;
  double worst_penetration = 0;  // m
};

// A session on the row's clip, the playhead a third of the way in, after the row's history was
// edited with the rule translator; std::nullopt (and `why`) when that fails.
std::optional<Session> session_after_history(const Row& r, std::string& why) {
  const test::Clip& c = clip_for(r.clip);
  auto s = Session::from_canonical(c.canonical, c.body_height);
  if (!s.ok()) {
    why = "session: " + s.status().message();
    return std::nullopt;
  }
  Session session = std::move(s).value();
  session.set_playhead(session.motion(0).frame_count() / 3);
  llm::RuleTranslator rules;
  if (!r.history.empty()) {
    for (const auto& h : split(r.history, " | ")) {
      auto e = session.edit(h, rules, r.context);
      if (!e.ok()) {
        why = "history '" + h + "' failed: " + e.status().message();
        return std::nullopt;
      }
    }
  }
  return session;
}

// Translates `r`; returns whether it matched, and in `got` what came out (and in `kind`, when given,
// failure_kind() of a miss).
bool run_row(const Row& r, std::string& got, std::string* kind = nullptr) {
  if (kind) *kind = "the history failed";
  auto made = session_after_history(r, got);
  if (!made) return false;
  Session& session = *made;
  llm::RuleTranslator rules;
  TranslationRequest req{r.instruction, r.context, &session};
  auto t = rules.translate(req);
  if (!t.ok()) {
    got = "error: " + t.status().message();
    return false;
  }
  got = describe(*t);
  const bool ok = matches(r.expected, *t);
  if (kind) *kind = ok ? "" : failure_kind(r.expected, *t);
  return ok;
}

std::map<std::string, Score> score(const std::vector<Row>& rows, bool print_failures) {
  std::map<std::string, Score> by;
  for (const Row& r : rows) {
    std::string got, kind;
    const bool ok = run_row(r, got, &kind);
    by[r.category].total++;
    by["ALL"].total++;
    if (ok) {
      by[r.category].right++;
      by["ALL"].right++;
    } else {
      by["ALL"].failures[kind]++;
      if (print_failures)
        std::printf("  FAIL %s [%s] ctx='%s' hist='%s' \"%s\"\n       want: %s\n       got:  %s\n       (%s)\n",
                    r.id.c_str(), r.clip.c_str(), r.context.c_str(), r.history.c_str(), r.instruction.c_str(),
                    r.expected.c_str(), got.c_str(), kind.c_str());
    }
  }
  return by;
}

double pct(const Score& s) { return s.total ? 100.0 * s.right / s.total : 0; }

// One line of a table's failures by kind (failure_kind()): counts only, so sealed tables print it too.
void print_failure_kinds(const char* table, const Score& s) {
  std::printf("%s failures by kind:", table);
  for (const auto& [kind, n] : s.failures) std::printf(" %s %d;", kind.c_str(), n);
  std::printf("\n");
}

// Prints a table's plausibility beside its Fidelity-Auto rate, and fails when its planted feet are
// lost on 1% of their frames or more, or an edit puts a foot more than 2 cm through the floor.
void check_plausibility(const char* table, const Score& s) {
  std::printf(
      "  %s plausibility: planted feet kept on %d of %d frames (%.2f%% lost), %d edits with a foot more than 2 cm "
      "through the floor (deepest %.3f m); Fidelity-Auto with the plausibility rule %d/%d = %.1f%%\n",
      table, s.planted - s.lost, s.planted, 100.0 * s.lost / std::max(1, s.planted), s.penetrating, s.worst_penetration,
      s.plausible_right, s.total, s.total ? 100.0 * s.plausible_right / s.total : 0.0);
  EXPECT_LT(s.lost, 0.01 * std::max(1, s.planted)) << table << ": planted feet lost on 1% of their frames or more";
  EXPECT_EQ(s.penetrating, 0) << table << ": " << s.penetrating << " edits put a foot more than 2 cm through the floor";
}

// Paraphrases.FreshTable floors: 10 points under the holdout rates measured after the fresh-table
// families were added (docs/NATURAL_LANGUAGE.md, "The fresh table"), rounded down.
constexpr double kFreshHoldoutAccuracyFloor = 69;  // measured 103/130 = 79.2% (60.8% before the families)
constexpr double kFreshHoldoutFidelityFloor = 77;  // measured 101/114 = 88.6% (71.9% before the families)

TEST(Paraphrases, TrainAndHoldoutAccuracy) {
  const std::string dir = MEO_PARAPHRASE_DIR;
  const auto train = read_rows(dir + "/paraphrases.tsv");
  const auto hold = read_rows(dir + "/paraphrases_holdout.tsv");
  ASSERT_GE(train.size() + hold.size(), 300u);
  const auto tr = score(train, true);
  // Holdout failures are not shown: never tune on them. MEO_PARAPHRASE_SHOW_HOLDOUT=1 prints them
  // for docs/NATURAL_LANGUAGE.md ("What still fails"), after the last change to the grammar only.
  const char* show = std::getenv("MEO_PARAPHRASE_SHOW_HOLDOUT");
  const auto ho = score(hold, show != nullptr && std::string(show) == "1");
  std::printf("%-22s %16s %16s\n", "category", "train", "holdout");
  for (const auto& [cat, s] : tr) {
    const Score h = ho.count(cat) ? ho.at(cat) : Score{};
    std::printf("%-22s %4d/%-4d %5.1f%% %4d/%-4d %5.1f%%\n", cat.c_str(), s.right, s.total, pct(s), h.right, h.total,
                pct(h));
  }
  EXPECT_GE(pct(ho.at("ALL")), 90.0) << "holdout accuracy under 90%";
}

// ---- end to end: Fidelity-Auto on the translated edits ------------------------------------

// A row whose expected essentials are an edit (not only "refuse" / "restore").
bool expects_edit(const Row& r) {
  for (const auto& alt : split(r.expected, " || ")) {
    const std::string a = trim(alt);
    if (a != "refuse" && a != "restore") return true;
  }
  return false;
}

// Runs the row's instruction through the session (after its history) with the rule translator;
// true when the edit ran and every one of its Fidelity-Auto checks passed. `why` says otherwise.
bool edit_passes(const Row& r, std::string& why, bool* at_limit = nullptr, Plausibility* plausibility = nullptr) {
  auto made = session_after_history(r, why);
  if (!made) return false;
  Session& session = *made;
  llm::RuleTranslator rules;
  auto e = session.edit(r.instruction, rules, r.context);
  if (!e.ok()) {
    why = "not run: " + e.status().message();
    return false;
  }
  if (plausibility != nullptr) *plausibility = e->plausibility;
  if (e->fidelity_passed == e->fidelity_total) {
    if (at_limit != nullptr) {
      for (const auto& o : e->ops) *at_limit = *at_limit || o.at_limit;
    }
    return true;
  }
  why = session.entry(session.motion_count() - 1).program;
  for (const auto& o : e->ops) {
    if (!o.passed) why += "\n       [" + o.text + ": " + o.check + "]";
  }
  return false;
}

Score fidelity(const std::vector<Row>& rows, bool print_failures) {
  Score sc;
  for (const Row& r : rows) {
    if (!expects_edit(r)) continue;
    std::string why;
    bool limited = false;
    Plausibility p;
    const bool ok = edit_passes(r, why, &limited, &p);
    sc.total++;
    sc.right += ok ? 1 : 0;
    sc.at_limit += ok && limited ? 1 : 0;
    sc.planted += p.planted_frames;
    sc.lost += p.planted_lost;
    sc.penetrating += p.worst_penetration > kPenetrationTolerance ? 1 : 0;
    sc.worst_penetration = std::max(sc.worst_penetration, p.worst_penetration);
    sc.plausible_right += ok && p.plausible() ? 1 : 0;
    if (!ok && print_failures)
      std::printf("  NOT PASSED %s [%s] ctx='%s' hist='%s' \"%s\"\n       %s\n", r.id.c_str(), r.clip.c_str(),
                  r.context.c_str(), r.history.c_str(), r.instruction.c_str(), why.c_str());
  }
  return sc;
}

// Every row that expects an edit, translated and run on its clip: the share whose Fidelity-Auto
// checks all pass (docs/NATURAL_LANGUAGE.md, "The paraphrase table"). A refused or failed edit
// counts as not passed. Fails under 90% on the holdout.
TEST(Paraphrases, TranslatedEditsPassFidelity) {
  const std::string dir = MEO_PARAPHRASE_DIR;
  const auto train = read_rows(dir + "/paraphrases.tsv");
  const auto hold = read_rows(dir + "/paraphrases_holdout.tsv");
  const Score tr = fidelity(train, true);
  const char* show = std::getenv("MEO_PARAPHRASE_SHOW_HOLDOUT");
  const Score ho = fidelity(hold, show != nullptr && std::string(show) == "1");
  std::printf("Fidelity-Auto end to end: train %d/%d = %.1f%%, holdout %d/%d = %.1f%%\n", tr.right, tr.total, pct(tr),
              ho.right, ho.total, pct(ho));
  std::printf("  passes resting on an op at its limit: train %d, holdout %d\n", tr.at_limit, ho.at_limit);
  check_plausibility("train", tr);
  check_plausibility("holdout", ho);
  ASSERT_GT(ho.total, 100);
  EXPECT_GE(pct(ho), 90.0) << "holdout Fidelity-Auto pass rate under 90%";
}

// ---- the fresh table ------------------------------------------------------------------------

// Is `expected` written in the matcher's syntax? Every alternative is `refuse`, `restore` or ops
// separated by ';', each `KIND JOINT... [occ=|amount=|time=]` with known names; `why` says what is
// wrong. A misspelt name would otherwise just never match.
bool well_formed(const std::string& expected, std::string& why) {
  const auto in = [](const std::string& pattern, std::initializer_list<const char*> names) {
    if (pattern == "*") return true;
    for (const auto& alt : split(pattern, "|")) {
      bool found = false;
      for (const char* n : names) found = found || alt == n;
      if (!found) return false;
    }
    return true;
  };
#define MEO_JOINTS                                                                                                     \
  "waist", "head", "chest", "left_shoulder", "right_shoulder", "left_elbow", "right_elbow", "left_hand", "right_hand", \
      "left_hip", "right_hip", "left_knee", "right_knee", "left_foot", "right_foot"
  const auto time_ok = [&](const std::string& t) {
    if (t == "start" || t == "middle" || t == "end" || t == "entire" || t == "playhead") return true;
    const auto p = split(t, ":");
    if (p.size() == 2)
      return p[0] == "frame" && !p[1].empty() && p[1].find_first_not_of("0123456789") == std::string::npos;
    return p.size() == 3 && in(p[0], {"when", "before", "after"}) && in(p[1], {MEO_JOINTS}) &&
           in(p[2], {"highest", "lowest", "midrange_height", "furthest_from_body", "closest_to_body", "touches_ground",
                     "leaves_ground"});
  };
  for (const auto& alt_raw : split(expected, " || ")) {
    const std::string alt = trim(alt_raw);
    if (alt == "refuse" || alt == "restore") continue;
    for (const auto& op_raw : split(alt, ";")) {
      std::istringstream words(op_raw);
      std::vector<std::string> pos;
      bool ok = true;
      for (std::string w; words >> w;) {
        const size_t eq = w.find('=');
        if (eq == std::string::npos) {
          pos.push_back(w);
          continue;
        }
        const std::string k = w.substr(0, eq), v = w.substr(eq + 1);
        if (k == "amount")
          ok = ok && in(v, {"slightly", "normal", "a_lot"});
        else if (k == "occ")
          ok = ok && (v == "all" || (!v.empty() && v.find_first_not_of("0123456789") == std::string::npos));
        else if (k == "time")
          for (const auto& t : split(v, "|")) ok = ok && time_ok(t);
        else
          ok = false;
      }
      const std::string kind = pos.empty() ? "" : pos[0];
      if (kind == "rotate")
        ok = ok && pos.size() == 3 && in(pos[1], {MEO_JOINTS}) && in(pos[2], {"flex", "extend", "abduct", "adduct"});
      else if (kind == "translate")
        ok = ok && pos.size() == 3 && in(pos[1], {MEO_JOINTS}) &&
             in(pos[2], {"up", "down", "forward", "backward", "outward", "inward"});
      else if (kind == "relative")
        ok = ok && pos.size() == 4 && in(pos[1], {MEO_JOINTS}) && in(pos[2], {MEO_JOINTS, "ground"}) &&
             in(pos[3], {"towards", "away", "above", "below", "in_front", "behind", "contact", "next_to"});
      else if (kind == "fix")
        ok = ok && pos.size() == 3 && in(pos[1], {MEO_JOINTS}) && in(pos[2], {MEO_JOINTS, "ground", "in_place"});
      else if (kind == "speed")
        ok = ok && pos.size() == 3 && in(pos[2], {"fast", "slow", "pause"});
      else
        ok = false;
      if (!ok) {
        why = "malformed op '" + trim(op_raw) + "'";
        return false;
      }
    }
  }
#undef MEO_JOINTS
  return true;
}

TEST(Paraphrases, WellFormedCatchesMalformedExpectations) {
  std::string why;
  EXPECT_TRUE(well_formed("translate right_foot up time=when:right_foot:highest occ=2 || refuse", why)) << why;
  EXPECT_TRUE(well_formed("relative left_hand head contact; speed * pause time=end || restore", why)) << why;
  EXPECT_FALSE(well_formed("translate right_foot upward", why));
  EXPECT_FALSE(well_formed("rotate left_knee flex time=when:left_knee:top", why));
  EXPECT_FALSE(well_formed("relative left_hand contact", why));
  EXPECT_FALSE(well_formed("rotate left_knee flex amount=lots", why));
  EXPECT_FALSE(well_formed("rotate left_knee flex ocurrence=2", why));
  EXPECT_NE(why.find("ocurrence"), std::string::npos) << why;
}

// Every row's expected string is well formed and its clip loads (each problem is a failure that
// names the row); false when a clip does not load, so the caller stops before scoring.
bool rows_are_usable(const std::vector<Row>& rows) {
  bool clips_ok = true;
  for (const Row& r : rows) {
    std::string why;
    EXPECT_TRUE(well_formed(r.expected, why)) << r.id << ": " << why << " in '" << r.expected << "'";
    try {
      clip_for(r.clip);
    } catch (const std::exception& e) {
      clips_ok = false;
      ADD_FAILURE() << r.id << ": clip " << r.clip << " does not load: " << e.what();
    }
  }
  return clips_ok;
}

// A second table, written later by someone who had seen docs/MEO_LANGUAGE.md and this matcher but
// never the rule grammar nor the rows above (tests/llm/data/paraphrases_fresh_*.tsv): an honest
// measure of how the rules generalize. Prints accuracy by category and the Fidelity-Auto rate for
// the fresh train and holdout files; failures only for train. Asserts the files parse, every
// expected string is well formed, every clip loads, and a holdout floor 10 points under the
// measured rates (docs/NATURAL_LANGUAGE.md, "The fresh table").
TEST(Paraphrases, FreshTable) {
  const std::string dir = MEO_PARAPHRASE_DIR;
  const auto train = read_rows(dir + "/paraphrases_fresh_train.tsv");
  const auto hold = read_rows(dir + "/paraphrases_fresh_holdout.tsv");
  ASSERT_GE(train.size(), 80u);
  ASSERT_GE(hold.size(), 80u);
  ASSERT_TRUE(rows_are_usable(train));
  ASSERT_TRUE(rows_are_usable(hold));
  std::printf("fresh train failures:\n");
  const auto tr = score(train, true);
  const auto ho = score(hold, false);  // never print the holdout's failures
  print_failure_kinds("fresh holdout", ho.at("ALL"));
  std::printf("fresh table %-18s %16s %16s\n", "category", "train", "holdout");
  std::map<std::string, bool> cats;
  for (const auto& [cat, s] : tr) cats[cat] = true;
  for (const auto& [cat, s] : ho) cats[cat] = true;
  for (const auto& [cat, unused] : cats) {
    const Score t = tr.count(cat) ? tr.at(cat) : Score{};
    const Score h = ho.count(cat) ? ho.at(cat) : Score{};
    std::printf("%-30s %4d/%-4d %5.1f%% %4d/%-4d %5.1f%%\n", cat.c_str(), t.right, t.total, pct(t), h.right, h.total,
                pct(h));
  }
  const Score ftr = fidelity(train, true);
  const Score fho = fidelity(hold, false);
  std::printf("fresh Fidelity-Auto end to end: train %d/%d = %.1f%%, holdout %d/%d = %.1f%%\n", ftr.right, ftr.total,
              pct(ftr), fho.right, fho.total, pct(fho));
  std::printf("  passes resting on an op at its limit: train %d, holdout %d\n", ftr.at_limit, fho.at_limit);
  check_plausibility("fresh train", ftr);
  check_plausibility("fresh holdout", fho);
  // Floors: 10 points under what the holdout measured (rounded down; see the constants above).
  EXPECT_GE(pct(ho.at("ALL")), kFreshHoldoutAccuracyFloor) << "fresh holdout accuracy fell";
  EXPECT_GE(pct(fho), kFreshHoldoutFidelityFloor) << "fresh holdout Fidelity-Auto rate fell";
}

// Paraphrases.BlindTable floors: 10 points under the rates measured the first (and only) time the
// blind table was run, rounded down.
constexpr double kBlindAccuracyFloor = 55;  // measured 94/143 = 65.7%
constexpr double kBlindFidelityFloor = 66;  // measured 94/123 = 76.4% (95/123 = 77.2% on the merged tree)

// A third table (tests/llm/data/paraphrases_blind.tsv), written blind: by someone who had read only
// docs/MEO_LANGUAGE.md and this matcher, never the rule grammar, its docs or any earlier table's rows.
// It is a measurement, never a tuning set: this test prints only accuracy by category and the
// Fidelity-Auto end-to-end rate, and deliberately no per-row failure (nor is there a switch to show
// them), so that no grammar change can be fitted to its rows. Asserts the file parses, has at least
// 100 rows, every expected string is well formed and every clip loads, and floors 10 points under
// the measured rates.
TEST(Paraphrases, BlindTable) {
  const std::string dir = MEO_PARAPHRASE_DIR;
  const auto rows = read_rows(dir + "/paraphrases_blind.tsv");
  ASSERT_GE(rows.size(), 100u);
  ASSERT_TRUE(rows_are_usable(rows));
  const auto by = score(rows, false);  // never print the blind table's failures
  print_failure_kinds("blind table", by.at("ALL"));
  std::printf("blind table %-18s %16s\n", "category", "accuracy");
  for (const auto& [cat, s] : by) std::printf("%-30s %4d/%-4d %5.1f%%\n", cat.c_str(), s.right, s.total, pct(s));
  const Score fid = fidelity(rows, false);
  std::printf("blind Fidelity-Auto end to end: %d/%d = %.1f%%; %d of the passes rest on an op at its limit\n",
              fid.right, fid.total, pct(fid), fid.at_limit);
  check_plausibility("blind", fid);
  EXPECT_GE(pct(by.at("ALL")), kBlindAccuracyFloor) << "blind table accuracy fell";
  EXPECT_GE(pct(fid), kBlindFidelityFloor) << "blind table Fidelity-Auto rate fell";
}

// The matcher itself can fail: a wrong joint, direction, amount, time or op count does not match.
TEST(Paraphrases, MatcherRejectsWrongPrograms) {
  Translation t;
  program::Op op;
  op.kind = program::OpKind::kTranslate;
  op.joint = "right_foot";
  op.direction = "up";
  op.time.fn = program::TimeFn::kWhenJoint;
  op.time.joint = "right_foot";
  op.time.moment = "highest";
  t.program.ops.push_back(op);
  EXPECT_TRUE(matches("translate right_foot up time=when:right_foot:highest", t));
  EXPECT_TRUE(matches("refuse || translate *_foot|right_foot up", t));
  EXPECT_FALSE(matches("translate left_foot up", t));
  EXPECT_FALSE(matches("translate right_foot down", t));
  EXPECT_FALSE(matches("translate right_foot up amount=a_lot", t));
  EXPECT_FALSE(matches("translate right_foot up time=start", t));
  EXPECT_FALSE(matches("translate right_foot up; rotate waist flex", t));
  EXPECT_FALSE(matches("refuse", t));
  EXPECT_FALSE(matches("translate right_foot up occ=2", t));
  t.program.ops[0].time.occurrence = "2";
  EXPECT_TRUE(matches("translate right_foot up time=when:right_foot:highest occ=2", t));
  EXPECT_FALSE(matches("translate right_foot up time=when:right_foot:highest", t));
  EXPECT_FALSE(matches("translate right_foot up occ=all", t));
  t.kind = Translation::Kind::kNotUnderstood;
  EXPECT_TRUE(matches("refuse", t));
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// The translator's reading and assumptions reach the edit report (and through its JSON the C ABI
// and Python): a side chosen from the motion is said there.
TEST(Paraphrases, ReportCarriesTheTranslation) {
  const test::Clip& c = clip_for("bandai-eval/dataset-2_raise-up-left-hand_normal_001.bvh");
  auto s = Session::from_canonical(c.canonical, c.body_height);
  ASSERT_TRUE(s.ok());
  llm::RuleTranslator rules;
  auto r = s->edit("raise the arm higher", rules, "a person raises a hand");
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->translation.translator, "rules");
  EXPECT_NE(r->translation.reading.find("left"), std::string::npos) << r->translation.reading;
  // Two assumptions: the side (from the motion) and the moment (the top of the raise, where the
  // motion already goes furthest: docs/NATURAL_LANGUAGE.md, "Phases of the motion").
  ASSERT_EQ(r->translation.assumptions.size(), 2u);
  EXPECT_NE(r->translation.assumptions[0].find("the context did not say"), std::string::npos)
      << r->translation.assumptions[0];
  EXPECT_NE(r->translation.assumptions[1].find("top of the raise"), std::string::npos) << r->translation.assumptions[1];
  const std::string json = report_to_json(*r);
  EXPECT_NE(json.find("\"assumptions\""), std::string::npos);
  EXPECT_NE(json.find("rises most in motion_0"), std::string::npos) << json;
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// ---- the notes table ------------------------------------------------------------------------

// FNV-1a, 32 bits, of a row id: the notes table's split (docs/NATURAL_LANGUAGE.md, "The notes
// table"). An even hash puts the row in the train half, an odd one in the held-out half.
uint32_t fnv1a32(const std::string& s) {
  uint32_t h = 2166136261u;
  for (unsigned char c : s) {
    h ^= c;
    h *= 16777619u;
  }
  return h;
}

bool is_notes_train(const Row& r) { return fnv1a32(r.id) % 2 == 0; }

// The held-out half's usability, counted and never shown: a malformed expectation or a clip that
// does not load is one more problem, with no row named.
int unusable_rows(const std::vector<Row>& rows) {
  int bad = 0;
  for (const Row& r : rows) {
    std::string why;
    if (!well_formed(r.expected, why)) ++bad;
    try {
      clip_for(r.clip);
    } catch (const std::exception&) {
      ++bad;
    }
  }
  return bad;
}

// Paraphrases.NotesTable floors (docs/NATURAL_LANGUAGE.md, "The notes table"), a little under the
// final held-out measurement of the notes reader, rounded down.
// Baseline (main's translator, 25bb9bb): train 74/166 = 44.6%, held-out 71/174 = 40.8%;
// Fidelity-Auto end to end train 119/159 = 74.8%, held-out 113/163 = 69.3%.
// Notes reader: train 144/166 = 86.7%, held-out 112/174 = 64.4%; Fidelity-Auto train 149/159 =
// 93.7%, held-out 141/163 = 86.5%.
// With the props stage and the motion's own times: train 154/166 = 92.8%, held-out 119/174 = 68.4%;
// Fidelity-Auto train 151/159 = 95.0%, held-out 146/163 = 89.6%.
// With the second round of families (docs/NATURAL_LANGUAGE.md, "The notes table"): train 158/166 =
// 95.2%, held-out 121/174 = 69.5%; Fidelity-Auto train 151/159 = 95.0%, held-out 146/163 = 89.6%.
// With the parse stage and the lexicon readings: train 159/166 = 95.8%, held-out 124/174 = 71.3%;
// Fidelity-Auto train 151/159 = 95.0%, held-out 148/163 = 90.8%.
// With the verbs, relations, describe, gaze, spans, conversation and fallback stages: train 163/166
// = 98.2%, held-out 132/174 = 75.9%; Fidelity-Auto train 154/159 = 96.9%, held-out 151/163 = 92.6%.
constexpr double kNotesHeldOutAccuracyFloor = 75;
constexpr double kNotesHeldOutFidelityFloor = 90;

// The notes table (tests/llm/data/paraphrases_notes.tsv): animators', directors' and coaches'
// notes written blind, split 50/50 by the FNV-1a hash of the row id. Only the train half may be
// read: its failures are printed (MEO_NOTES_SHOW_TRAIN=1 prints every train row). The held-out half
// is printed only as counts, by category and overall, never a row, an instruction or an id.
TEST(Paraphrases, NotesTable) {
  const std::string dir = MEO_PARAPHRASE_DIR;
  const auto rows = read_rows(dir + "/paraphrases_notes.tsv");
  ASSERT_GE(rows.size(), 250u);
  std::vector<Row> train, held;
  for (const Row& r : rows) (is_notes_train(r) ? train : held).push_back(r);
  ASSERT_TRUE(rows_are_usable(train));
  const int bad = unusable_rows(held);
  EXPECT_EQ(bad, 0) << bad << " held-out rows are malformed or have a clip that does not load";
  const char* show = std::getenv("MEO_NOTES_SHOW_TRAIN");
  if (show != nullptr && std::string(show) == "1") {
    for (const Row& r : train)
      std::printf("  ROW %s [%s] %s ctx='%s' hist='%s' \"%s\"\n       want: %s\n", r.id.c_str(), r.clip.c_str(),
                  r.category.c_str(), r.context.c_str(), r.history.c_str(), r.instruction.c_str(), r.expected.c_str());
  }
  std::printf("notes train failures:\n");
  const auto tr = score(train, true);
  const auto ho = score(held, false);  // never print a held-out row
  print_failure_kinds("notes held-out", ho.at("ALL"));
  std::printf("notes table %-18s %16s %16s\n", "category", "train", "held-out");
  std::map<std::string, bool> cats;
  for (const auto& [cat, s] : tr) cats[cat] = true;
  for (const auto& [cat, s] : ho) cats[cat] = true;
  for (const auto& [cat, unused] : cats) {
    const Score t = tr.count(cat) ? tr.at(cat) : Score{};
    const Score h = ho.count(cat) ? ho.at(cat) : Score{};
    std::printf("%-30s %4d/%-4d %5.1f%% %4d/%-4d %5.1f%%\n", cat.c_str(), t.right, t.total, pct(t), h.right, h.total,
                pct(h));
  }
  const Score ftr = fidelity(train, true);
  const Score fho = fidelity(held, false);
  std::printf("notes Fidelity-Auto end to end: train %d/%d = %.1f%%, held-out %d/%d = %.1f%%\n", ftr.right, ftr.total,
              pct(ftr), fho.right, fho.total, pct(fho));
  std::printf("  passes resting on an op at its limit: train %d, held-out %d\n", ftr.at_limit, fho.at_limit);
  check_plausibility("notes train", ftr);
  check_plausibility("notes held-out", fho);
  ASSERT_TRUE(ho.count("ALL"));
  EXPECT_GE(pct(ho.at("ALL")), kNotesHeldOutAccuracyFloor) << "notes held-out accuracy fell";
  EXPECT_GE(pct(fho), kNotesHeldOutFidelityFloor) << "notes held-out Fidelity-Auto rate fell";
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// MEO_PARAPHRASE_PROBE=FILE: prints what the rule translator makes of each row of FILE (the table
// format), for trying phrasings by hand; skipped otherwise.
TEST(Paraphrases, Probe) {
  const char* file = std::getenv("MEO_PARAPHRASE_PROBE");
  if (file == nullptr) GTEST_SKIP() << "MEO_PARAPHRASE_PROBE is not set";
  for (const Row& r : read_rows(file)) {
    std::string got;
    const bool ok = run_row(r, got);
    std::printf("%s \"%s\"\n    %s\n", ok ? "OK  " : "MISS", r.instruction.c_str(), got.c_str());
    // The reading and its assumptions, to see which stage read what.
    std::string why;
    if (auto s = session_after_history(r, why)) {
      llm::RuleTranslator rules;
      auto t = rules.translate(TranslationRequest{r.instruction, r.context, &*s});
      if (t.ok()) std::printf("    reading: %s\n", t->message.c_str());
    }
  }
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// The dev notes (tests/llm/data/notes_dev_*.tsv): notes written by the people who work on the
// notes reader, in the notes table's families, each batch before the reader changes that followed
// it (docs/NATURAL_LANGUAGE.md, "The notes table"). They are tuned on, so every failure is printed;
// the floors keep what was reached (a little under it, rounded down). Main's reader before them:
// 69/83, 38/46, 18/27, 25/30.
struct DevBatch {
  const char* file;
  double floor;  // percent
};
constexpr DevBatch kDevBatches[] = {
    {"notes_dev_helper22.tsv", 90},   // measured 77/83 = 92.8%
    {"notes_dev_helper22b.tsv", 85},  // measured 41/46 = 89.1%
    {"notes_dev_helper22c.tsv", 75},  // measured 22/27 = 81.5%
    {"notes_dev_helper22d.tsv", 85},  // measured 28/30 = 93.3%
    {"notes_dev8.tsv", 70},           // batch 8 (two writers who saw only docs/MEO_LANGUAGE.md and the clips):
                                      // measured 164/220 = 74.5% (96/220 = 43.6% before the round)
};

TEST(Paraphrases, DevNotes) {
  const std::string dir = MEO_PARAPHRASE_DIR;
  for (const DevBatch& batch : kDevBatches) {
    const auto rows = read_rows(dir + "/" + batch.file);
    ASSERT_GE(rows.size(), 25u) << batch.file;
    ASSERT_TRUE(rows_are_usable(rows));
    std::printf("dev notes %s failures:\n", batch.file);
    const auto by = score(rows, true);
    std::printf("dev notes %s %-20s %16s\n", batch.file, "category", "accuracy");
    for (const auto& [cat, s] : by) std::printf("%-30s %4d/%-4d %5.1f%%\n", cat.c_str(), s.right, s.total, pct(s));
    const Score fid = fidelity(rows, true);
    std::printf("dev notes %s Fidelity-Auto end to end: %d/%d = %.1f%%\n", batch.file, fid.right, fid.total, pct(fid));
    EXPECT_GE(pct(by.at("ALL")), batch.floor) << batch.file << ": dev notes accuracy fell";
  }
}

// Dev batches 5 and 6 (tests/llm/data/notes_dev5.tsv, notes_dev6.tsv): written by two helpers who
// saw only docs/MEO_LANGUAGE.md and the clip list, committed before the reader changes that
// followed them, and split 50/50 by the FNV-1a hash of the row id as the notes table is. The dev
// half (an even hash) is tuned on and its failures printed; the sealed half is printed only as
// counts, by category and overall: it measures what generalizes to notes nobody looked at.
// Main's reader before them (595e061): see docs/NATURAL_LANGUAGE.md, "The notes table".
struct SealedBatch {
  const char* file;
  double dev_floor, sealed_floor;  // percent
};
constexpr SealedBatch kSealedBatches[] = {
    {"notes_dev5.tsv", 80, 55},  // measured dev 53/66 = 80.3%, sealed 37/66 = 56.1% (before: 31/66, 33/66)
    {"notes_dev6.tsv", 90, 65},  // measured dev 58/64 = 90.6%, sealed 44/66 = 66.7% (before: 33/64, 38/66)
};

constexpr double kSealedNotesFloor = 55;  // measured 75/130 = 57.7% (main's reader before the round: 71/130)

TEST(Paraphrases, DevNotesSealed) {
  const std::string dir = MEO_PARAPHRASE_DIR;
  for (const SealedBatch& batch : kSealedBatches) {
    const auto rows = read_rows(dir + "/" + batch.file);
    ASSERT_GE(rows.size(), 100u) << batch.file;
    std::vector<Row> dev, sealed;
    for (const Row& r : rows) (is_notes_train(r) ? dev : sealed).push_back(r);
    ASSERT_TRUE(rows_are_usable(dev));
    const int bad = unusable_rows(sealed);
    EXPECT_EQ(bad, 0) << bad << " sealed rows of " << batch.file << " are malformed or have a clip that does not load";
    std::printf("dev notes %s, dev half failures:\n", batch.file);
    const auto d = score(dev, true);
    const auto h = score(sealed, false);  // never print a sealed row
    print_failure_kinds("sealed half", h.at("ALL"));
    std::printf("dev notes %s %-14s %16s %16s\n", batch.file, "category", "dev", "sealed");
    std::map<std::string, bool> cats;
    for (const auto& [cat, s] : d) cats[cat] = true;
    for (const auto& [cat, s] : h) cats[cat] = true;
    for (const auto& [cat, unused] : cats) {
      const Score a = d.count(cat) ? d.at(cat) : Score{};
      const Score b = h.count(cat) ? h.at(cat) : Score{};
      std::printf("%-30s %4d/%-4d %5.1f%% %4d/%-4d %5.1f%%\n", cat.c_str(), a.right, a.total, pct(a), b.right, b.total,
                  pct(b));
    }
    const Score fd = fidelity(dev, true);
    const Score fs = fidelity(sealed, false);
    std::printf("dev notes %s Fidelity-Auto end to end: dev %d/%d = %.1f%%, sealed %d/%d = %.1f%%\n", batch.file,
                fd.right, fd.total, pct(fd), fs.right, fs.total, pct(fs));
    ASSERT_TRUE(d.count("ALL") && h.count("ALL"));
    EXPECT_GE(pct(d.at("ALL")), batch.dev_floor) << batch.file << ": dev half accuracy fell";
    EXPECT_GE(pct(h.at("ALL")), batch.sealed_floor) << batch.file << ": sealed half accuracy fell";
  }
}

// Sealed batches 7 and 9 (tests/llm/data/notes_sealed7.tsv, notes_sealed9.tsv): each written by a
// helper who saw only docs/MEO_LANGUAGE.md and the clip list, committed before the reader changes
// that followed it, and never tuned on: every row is sealed, printed only as counts by category and
// overall, and its failures by kind (docs/NATURAL_LANGUAGE.md, "The notes table").
struct Sealed {
  const char* file;
  double floor;  // percent
};
constexpr Sealed kSealed[] = {
    {"notes_sealed7.tsv", kSealedNotesFloor},
    {"notes_sealed9.tsv", 60},  // measured 89/140 = 63.6% (77/140 = 55.0% before the round)
};

TEST(Paraphrases, SealedNotes) {
  const std::string dir = MEO_PARAPHRASE_DIR;
  for (const Sealed& table : kSealed) {
    const auto rows = read_rows(dir + "/" + table.file);
    ASSERT_GE(rows.size(), 100u) << table.file;
    const int bad = unusable_rows(rows);
    EXPECT_EQ(bad, 0) << bad << " sealed rows of " << table.file << " are malformed or have a clip that does not load";
    const auto by = score(rows, false);  // never print a sealed row
    std::printf("sealed notes %s %-18s %16s\n", table.file, "category", "accuracy");
    for (const auto& [cat, sc] : by) std::printf("%-30s %4d/%-4d %5.1f%%\n", cat.c_str(), sc.right, sc.total, pct(sc));
    print_failure_kinds("sealed notes", by.at("ALL"));
    const Score fid = fidelity(rows, false);
    std::printf("sealed notes %s Fidelity-Auto end to end: %d/%d = %.1f%%\n", table.file, fid.right, fid.total,
                pct(fid));
    ASSERT_TRUE(by.count("ALL"));
    EXPECT_GE(pct(by.at("ALL")), table.floor) << table.file << ": sealed notes accuracy fell";
  }
}

}  // namespace
}  // namespace meo
