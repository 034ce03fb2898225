// The RuleTranslator's reading in words (docs/NATURAL_LANGUAGE.md, "The edit report"): what each
// operation does and when, for the CLI and the edit report's translation.reading.
#include <string>

#include "rule_reader.hpp"

namespace meo::llm::detail {
using program::Op;
using program::OpKind;
using program::TimeExpr;
using program::TimeFn;

namespace {

std::string words(const std::string& name) {
  std::string s = name;
  for (char& c : s) c = c == '_' ? ' ' : c;
  return s;
}

// "every time", "the 2nd time", "the time nearest the playhead" (docs/MEO_LANGUAGE.md, "Repeated moments").
std::string which(const TimeExpr& t) {
  if (t.occurrence.empty()) return "";
  if (t.occurrence == "all") return " (every time)";
  if (t.occurrence == "playhead") return " (the time nearest the playhead)";
  return " (time number " + t.occurrence + ")";
}

std::string when(const TimeExpr& t) {
  switch (t.fn) {
    case TimeFn::kAtFrame:
      return "at frame " + std::to_string(t.frame);
    case TimeFn::kGlobalMoment:
      return t.moment == "entire_motion" ? "the whole time" : "at the " + words(t.moment);
    case TimeFn::kCurrentFrame:
      return "at the playhead";
    case TimeFn::kWhenJoint:
    case TimeFn::kAsJoint:
      return "when the " + words(t.joint) + " is " + words(t.moment) + which(t);
    case TimeFn::kBeforeJoint:
      return "just before the " + words(t.joint) + " is " + words(t.moment) + which(t);
    case TimeFn::kAfterJoint:
      return "just after the " + words(t.joint) + " is " + words(t.moment) + which(t);
  }
  return "";
}

std::string span(const Op& o) {
  if (!o.end || *o.end == o.time) return when(o.time);
  return "from " + when(o.time).substr(when(o.time).rfind("at ", 0) == 0 ? 3 : 0) + " to " +
         when(*o.end).substr(when(*o.end).rfind("at ", 0) == 0 ? 3 : 0);
}

}  // namespace

std::string explain(const std::vector<Op>& ops) {
  std::string out;
  for (const Op& o : ops) {
    std::string s;
    const std::string amount = o.amount == "normal" ? "" : " (" + words(o.amount) + ")";
    switch (o.kind) {
      case OpKind::kRotate:
        s = o.direction + " the " + words(o.joint) + amount + " " + when(o.time);
        break;
      case OpKind::kTranslate:
        s = "move the " + words(o.joint) + " " + o.direction + amount + " " + when(o.time);
        break;
      case OpKind::kRelativeTranslate:
        s = "the " + words(o.joint) + " " + words(o.direction) + " the " + words(o.target) + " " + span(o);
        break;
      case OpKind::kFixJoint:
        s = "keep the " + words(o.joint) + (o.target == "in_place" ? " in place" : " on the " + words(o.target)) + " " +
            span(o);
        break;
      case OpKind::kChangeSpeed:
        s = (o.speed == "pause"  ? std::string("pause")
             : o.speed == "fast" ? "faster"
                                 : "slower") +
            amount + " " + span(o);
        break;
    }
    out += (out.empty() ? "" : "; ") + s;
  }
  return out;
}

}  // namespace meo::llm::detail
