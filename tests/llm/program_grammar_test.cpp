// The GBNF grammar of the program form (meo/llm/program_grammar.hpp): its rules are well formed (each
// defined once, every one referenced defined), every vocabulary word is one of its literals, and a
// small GBNF matcher written here accepts the JSON of valid programs (which the reply reader also
// reads) and refuses a word outside the vocabulary, a property out of order and a missing one.
#include "meo/llm/program_grammar.hpp"

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "meo/core/program/vocabulary.hpp"
#include "meo/llm/reply_reader.hpp"

namespace meo {
namespace {

using json = nlohmann::ordered_json;
using program::OpKind;

// One item of a rule body: a literal, a character class, a rule name or a group, with a repeat.
struct Item {
  enum Type { kLiteral, kClass, kRef, kGroup } type = kLiteral;
  std::string text;                             // literal text or rule name
  bool negated = false;                         // kClass
  std::vector<std::pair<char, char>> ranges;    // kClass
  std::vector<std::vector<Item>> alternatives;  // kGroup
  char repeat = 0;                              // 0, '*', '+', '?'
};
using Alternatives = std::vector<std::vector<Item>>;

// A parser of the GBNF this project writes (literals, classes, names, groups, * + ?).
class GbnfParser {
 public:
  explicit GbnfParser(std::string body) : s_(std::move(body)) {}
  Alternatives parse() {
    Alternatives a = alternatives();
    skip();
    if (i_ != s_.size()) throw std::runtime_error("unexpected '" + s_.substr(i_, 10) + "'");
    return a;
  }
  std::set<std::string> refs;

 private:
  void skip() {
    while (i_ < s_.size() && s_[i_] == ' ') ++i_;
  }
  char escaped() {
    const char c = s_.at(i_++);
    if (c != '\\') return c;
    const char e = s_.at(i_++);
    if (e == 'n') return '\n';
    if (e == 't') return '\t';
    if (e == 'x') {
      const char v = static_cast<char>(std::stoi(s_.substr(i_, 2), nullptr, 16));
      i_ += 2;
      return v;
    }
    return e;
  }
  Alternatives alternatives() {
    Alternatives a{sequence()};
    for (skip(); i_ < s_.size() && s_[i_] == '|'; skip()) {
      ++i_;
      a.push_back(sequence());
    }
    return a;
  }
  std::vector<Item> sequence() {
    std::vector<Item> seq;
    for (skip(); i_ < s_.size() && s_[i_] != '|' && s_[i_] != ')'; skip()) {
      Item it;
      const char c = s_[i_];
      if (c == '"') {
        ++i_;
        while (s_.at(i_) != '"') it.text += escaped();
        ++i_;
      } else if (c == '[') {
        it.type = Item::kClass;
        ++i_;
        if (s_[i_] == '^') it.negated = (++i_, true);
        while (s_.at(i_) != ']') {
          const char lo = escaped();
          char hi = lo;
          if (s_[i_] == '-' && s_[i_ + 1] != ']') hi = (++i_, escaped());
          it.ranges.emplace_back(lo, hi);
        }
        ++i_;
      } else if (c == '(') {
        it.type = Item::kGroup;
        ++i_;
        it.alternatives = alternatives();
        if (s_.at(i_) != ')') throw std::runtime_error("unclosed group");
        ++i_;
      } else {
        it.type = Item::kRef;
        while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '-'))
          it.text += s_[i_++];
        if (it.text.empty()) throw std::runtime_error("unexpected '" + s_.substr(i_, 10) + "'");
        refs.insert(it.text);
      }
      if (i_ < s_.size() && (s_[i_] == '*' || s_[i_] == '+' || s_[i_] == '?')) it.repeat = s_[i_++];
      seq.push_back(std::move(it));
    }
    return seq;
  }
  std::string s_;
  size_t i_ = 0;
};

struct Grammar {
  std::map<std::string, Alternatives> rules;
  std::set<std::string> referenced;
};

Grammar parse_grammar(const std::string& text) {
  Grammar g;
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    const std::string line = text.substr(start, end - start);
    start = end == std::string::npos ? text.size() : end + 1;
    const size_t sep = line.find(" ::= ");
    if (sep == std::string::npos) throw std::runtime_error("not a rule: " + line);
    const std::string name = line.substr(0, sep);
    if (g.rules.count(name)) throw std::runtime_error("rule defined twice: " + name);
    GbnfParser p(line.substr(sep + 5));
    g.rules[name] = p.parse();
    g.referenced.insert(p.refs.begin(), p.refs.end());
  }
  return g;
}

// The end positions where `alternatives` can match `in` from `pos`.
class Matcher {
 public:
  Matcher(const Grammar& g, const std::string& in) : g_(g), in_(in) {}
  std::set<size_t> alternatives(const Alternatives& a, size_t pos) {
    std::set<size_t> out;
    for (const auto& seq : a) {
      std::set<size_t> at{pos};
      for (const Item& it : seq) {
        std::set<size_t> next;
        for (size_t p : at) {
          const auto ends = repeated(it, p);
          next.insert(ends.begin(), ends.end());
        }
        at = std::move(next);
        if (at.empty()) break;
      }
      out.insert(at.begin(), at.end());
    }
    return out;
  }

 private:
  std::set<size_t> repeated(const Item& it, size_t pos) {
    if (it.repeat == 0) return once(it, pos);
    std::set<size_t> out, frontier{pos};
    if (it.repeat != '+') out.insert(pos);
    for (int round = 0; !frontier.empty(); ++round) {
      std::set<size_t> next;
      for (size_t p : frontier) {
        for (size_t e : once(it, p)) {
          if (e != p && out.insert(e).second) next.insert(e);
        }
      }
      frontier = it.repeat == '?' ? std::set<size_t>{} : std::move(next);
    }
    return out;
  }
  std::set<size_t> once(const Item& it, size_t pos) {
    switch (it.type) {
      case Item::kLiteral:
        return in_.compare(pos, it.text.size(), it.text) == 0 ? std::set<size_t>{pos + it.text.size()}
                                                              : std::set<size_t>{};
      case Item::kClass: {
        if (pos >= in_.size()) return {};
        bool in = false;
        for (const auto& [lo, hi] : it.ranges) in = in || (in_[pos] >= lo && in_[pos] <= hi);
        return in != it.negated ? std::set<size_t>{pos + 1} : std::set<size_t>{};
      }
      case Item::kRef:
        return alternatives(g_.rules.at(it.text), pos);
      case Item::kGroup:
        return alternatives(it.alternatives, pos);
    }
    return {};
  }
  const Grammar& g_;
  const std::string& in_;
};

bool matches(const Grammar& g, const std::string& text) {
  Matcher m(g, text);
  return m.alternatives(g.rules.at("root"), 0).count(text.size()) == 1;
}

json when(const std::string& fn, const std::string& joint, const std::string& moment, json is_verb, json occurrence) {
  return {{"fn", fn}, {"joint", joint}, {"moment", moment}, {"is_verb", is_verb}, {"occurrence", occurrence}};
}

json edit(json ops, const std::string& reasoning = "restate, joints, timing, verb") {
  return {{"reasoning", reasoning}, {"kind", "program"},  {"message", nullptr},
          {"load", "motion_0"},     {"save", "motion_1"}, {"ops", std::move(ops)}};
}

// Valid programs over every operator and time function, their words taken from the vocabulary.
std::vector<json> samples() {
  const std::string rt = program::editable_joints(OpKind::kRelativeTranslate)[0];
  const std::string fix = program::editable_joints(OpKind::kFixJoint)[0];
  return {
      edit({{{"op", "translate"},
             {"joint", "left_hand"},
             {"direction", "up"},
             {"amount", nullptr},
             {"time", {{"fn", "at_global_moment"}, {"moment", program::global_moments()[0]}}}}}),
      edit({{{"op", "rotate"},
             {"joint", "head"},
             {"direction", program::directions_for(OpKind::kRotate, "head")[0]},
             {"amount", program::amounts()[0]},
             {"time", when("when_joint", "right_foot", "highest", true, "all")}},
            {{"op", "change_speed"},
             {"speed", program::speeds()[0]},
             {"amount", nullptr},
             {"start", {{"fn", "get_current_frame"}}},
             {"end", {{"fn", "at_frame"}, {"frame", 40}}}}},
           "a \"quoted\" word\nand a new line"),
      edit({{{"op", "relative_translate"},
             {"joint", rt},
             {"target", program::targets_for(OpKind::kRelativeTranslate)[0]},
             {"direction", program::directions_for(OpKind::kRelativeTranslate, rt)[0]},
             {"amount", nullptr},
             {"start", when("after_joint", "left_foot", "touches_ground", false, 2)},
             {"end", nullptr}},
            {{"op", "fix_joint"},
             {"joint", fix},
             {"location", program::targets_for(OpKind::kFixJoint)[0]},
             {"start", when("before_joint", "left_hand", "lowest", nullptr, "playhead")},
             {"end", when("as_joint", "left_hand", "highest", nullptr, nullptr)}}}),
  };
}

TEST(ProgramGrammar, RulesAreWellFormed) {
  const Grammar g = parse_grammar(llm::program_grammar_gbnf());
  ASSERT_TRUE(g.rules.count("root"));
  for (const std::string& r : g.referenced) EXPECT_TRUE(g.rules.count(r)) << "rule " << r << " is not defined";
  for (const auto& [name, body] : g.rules) {
    (void)body;
    EXPECT_TRUE(name == "root" || g.referenced.count(name)) << "rule " << name << " is never used";
  }
}

TEST(ProgramGrammar, EveryVocabularyWordIsALiteral) {
  const std::string& text = llm::program_grammar_gbnf();
  std::vector<std::string> all = program::joint_names();
  for (const auto* list :
       {&program::speeds(), &program::amounts(), &program::global_moments(), &program::joint_moments()}) {
    all.insert(all.end(), list->begin(), list->end());
  }
  for (OpKind k : {OpKind::kRotate, OpKind::kTranslate, OpKind::kRelativeTranslate, OpKind::kFixJoint}) {
    for (const std::string& j : program::editable_joints(k)) {
      const auto d = program::directions_for(k, j);
      all.insert(all.end(), d.begin(), d.end());
    }
    const auto t = program::targets_for(k);
    all.insert(all.end(), t.begin(), t.end());
  }
  for (const std::string& w : all) EXPECT_NE(text.find("\"\\\"" + w + "\\\"\""), std::string::npos) << w;
}

TEST(ProgramGrammar, ValidProgramsMatchAndOthersDoNot) {
  const Grammar g = parse_grammar(llm::program_grammar_gbnf());
  for (const json& j : samples()) {
    for (int indent : {-1, 2}) {
      const std::string text = j.dump(indent);
      EXPECT_TRUE(matches(g, text)) << text;
      // The same object is a program to the reply reader.
      const llm::ReplyReading r = llm::read_reply_text(text);
      EXPECT_EQ(r.kind, llm::ReplyReading::Kind::kProgram) << r.message << "\n" << text;
    }
  }
  const json undo = {{"reasoning", "undo"}, {"kind", "undo"},     {"message", nullptr},
                     {"load", "motion_0"},  {"save", "motion_2"}, {"ops", json::array()}};
  EXPECT_TRUE(matches(g, undo.dump()));
  json bad_joint = samples()[0];
  bad_joint["ops"][0]["joint"] = "left_wing";
  EXPECT_FALSE(matches(g, bad_joint.dump()));
  json missing = samples()[0];
  missing.erase("message");
  EXPECT_FALSE(matches(g, missing.dump()));
  json reordered = {{"kind", "program"},  {"reasoning", "r"},   {"message", nullptr},
                    {"load", "motion_0"}, {"save", "motion_1"}, {"ops", json::array()}};
  EXPECT_FALSE(matches(g, reordered.dump()));
  EXPECT_FALSE(matches(g, samples()[0].dump() + "x"));
}

}  // namespace
}  // namespace meo
