#include "meo/core/program/parser.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "meo/core/limits.hpp"
#include "meo/core/program/validator.hpp"
#include "meo/core/program/vocabulary.hpp"
#include "tokenizer.hpp"

namespace meo::program {
namespace {

using detail::Tok;
using detail::Token;

std::string at_line(int line) { return "line " + std::to_string(line) + ": "; }

// A parsed expression before it is given meaning.
struct Value {
  enum Kind { kString, kNumber, kBool, kNone, kList, kCall } kind = kNone;
  std::string text;  // string value, number spelling, function name
  double number = 0;
  bool boolean = false;
  std::vector<Value> items;  // list items or positional arguments
  std::vector<std::pair<std::string, Value>> kwargs;
  int line = 0;
};

const char* kind_name(Value::Kind k) {
  switch (k) {
    case Value::kString:
      return "a string";
    case Value::kNumber:
      return "a number";
    case Value::kBool:
      return "True/False";
    case Value::kNone:
      return "None";
    case Value::kList:
      return "a list";
    case Value::kCall:
      return "a call";
  }
  return "?";
}

const char* kForbiddenKeywords[] = {"import",   "from",  "for",    "while",   "if",     "elif",  "else",
                                    "with",     "try",   "except", "finally", "lambda", "class", "global",
                                    "nonlocal", "yield", "async",  "await",   "del",    "raise", "assert",
                                    "def",      "in",    "not",    "and",     "or",     "is",    "print"};

bool is_forbidden_keyword(const std::string& s) {
  for (const char* k : kForbiddenKeywords) {
    if (s == k) return true;
  }
  return false;
}

std::string keyword_message(const std::string& k) {
  if (k == "import" || k == "from") return "imports are not allowed; every MEO function is already available";
  if (k == "for" || k == "while") return "'" + k + "' loops are not allowed; a program is a flat list of calls";
  if (k == "if" || k == "elif" || k == "else") return "conditionals are not allowed; a program is a flat list of calls";
  if (k == "def") return "a nested 'def' is not allowed; write one function";
  if (k == "lambda" || k == "class") return "'" + k + "' is not allowed; a program is a flat list of calls";
  if (k == "print") return "print() is not an MEO function";
  return "'" + k + "' is not allowed in a program";
}

// "50": digits only (at most 20), the one string form of a frame number accepted.
bool whole_number_text(const std::string& t) {
  if (t.empty() || t.size() > 20) return false;
  for (char c : t) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

class Parser {
 public:
  Parser(std::vector<Token> tokens, const ParseLimits& limits) : t_(std::move(tokens)), limits_(limits) {}

  Expected<Program> parse() {
    skip_newlines();
    if (!(peek().kind == Tok::kName && peek().text == "def")) {
      return ParseError("no 'def' found: a program is `def edit():` followed by indented MEO calls");
    }
    next();
    if (peek().kind != Tok::kName) return ParseError(at_line(peek().line) + "expected a function name after 'def'");
    program_.function_name = next().text;
    if (!expect("(")) return err_;
    // Parameters are tolerated (and ignored) as plain names.
    while (!is_punct(")")) {
      if (peek().kind != Tok::kName)
        return ParseError(at_line(peek().line) + "expected ')' after 'def " + program_.function_name + "('");
      next();
      if (is_punct(",")) next();
    }
    next();
    if (is_punct("->")) {
      next();
      if (peek().kind == Tok::kName) next();
    }
    if (!expect(":")) return err_;
    int statements = 0;
    while (peek().kind != Tok::kEnd) {
      if (peek().kind == Tok::kNewline) {
        next();
        continue;
      }
      if (++statements > limits_.max_statements) {
        return ParseError(at_line(peek().line) + "too many statements (the limit is " +
                          std::to_string(limits_.max_statements) + ")");
      }
      Status s = statement();
      if (!s.ok()) return s;
    }
    if (program_.load.empty())
      return ParseError("the program never calls load_motion(\"motion_N\"); add it as the first line");
    if (program_.save.empty())
      return ParseError("the program never calls save_motion(\"motion_N\"); add it as the last line");
    return program_;
  }

 private:
  const Token& peek(size_t k = 0) const { return t_[std::min(pos_ + k, t_.size() - 1)]; }
  const Token& next() { return t_[std::min(pos_++, t_.size() - 1)]; }
  bool is_punct(const char* p) const { return peek().kind == Tok::kPunct && peek().text == p; }
  void skip_newlines() {
    while (peek().kind == Tok::kNewline) next();
  }
  bool expect(const char* p) {
    if (is_punct(p)) {
      next();
      return true;
    }
    err_ = ParseError(at_line(peek().line) + "expected '" + p + "' but found " + describe(peek()));
    return false;
  }
  static std::string describe(const Token& t) {
    switch (t.kind) {
      case Tok::kName:
        return "'" + t.text + "'";
      case Tok::kNumber:
        return "the number " + t.text;
      case Tok::kString:
        return "a string";
      case Tok::kPunct:
        return "'" + t.text + "'";
      case Tok::kNewline:
        return "the end of the line";
      case Tok::kEnd:
        return "the end of the program";
    }
    return "?";
  }

  Status statement() {
    const Token& first = peek();
    const int line = first.line;
    if (first.kind == Tok::kString) {  // docstring
      next();
      return end_of_statement();
    }
    if (first.kind != Tok::kName) {
      return ParseError(at_line(line) + "expected an MEO call but found " + describe(first));
    }
    if (first.text == "pass") {
      next();
      return end_of_statement();
    }
    if (first.text == "return") {
      next();
      if (peek().kind == Tok::kNewline || peek().kind == Tok::kEnd) return Status::Ok();
    } else if (is_forbidden_keyword(first.text)) {
      return ParseError(at_line(line) + keyword_message(first.text));
    }
    // name = expr
    if (peek().kind == Tok::kName && peek(1).kind == Tok::kPunct && peek(1).text == "=") {
      const std::string name = next().text;
      next();
      Value v;
      Status s = expression(0, &v);
      if (!s.ok()) return s;
      if (v.kind == Value::kCall &&
          (v.text == "load_motion" || v.text == "save_motion" || v.text.rfind("do_", 0) == 0)) {
        s = call_statement(v);
        if (!s.ok()) return s;
      }
      bindings_[name] = v;
      return end_of_statement();
    }
    Value v;
    Status s = expression(0, &v);
    if (!s.ok()) return s;
    if (v.kind != Value::kCall) {
      return ParseError(at_line(line) + "a bare " + std::string(kind_name(v.kind)) +
                        " does nothing; expected an MEO call");
    }
    s = call_statement(v);
    if (!s.ok()) return s;
    return end_of_statement();
  }

  Status end_of_statement() {
    if (is_punct(";")) next();
    if (peek().kind == Tok::kNewline || peek().kind == Tok::kEnd) return Status::Ok();
    const Token& t = peek();
    if (t.kind == Tok::kPunct && t.text == ".") {
      return ParseError(at_line(t.line) + "attribute access ('.') is not allowed; call the MEO functions directly");
    }
    if (t.kind == Tok::kPunct && t.text == "[")
      return ParseError(at_line(t.line) + "indexing ('[...]') is not allowed");
    if (t.kind == Tok::kPunct && t.text != "," && t.text != ")" && t.text != "]") {
      return ParseError(at_line(t.line) + "operators such as '" + t.text +
                        "' are not allowed; write each value as a literal");
    }
    return ParseError(at_line(t.line) + "expected the end of the statement but found " + describe(t));
  }

  Status expression(int depth, Value* out) {
    if (depth > limits_.max_depth) {
      return ParseError(at_line(peek().line) + "nesting is too deep (the limit is " +
                        std::to_string(limits_.max_depth) + ")");
    }
    const Token& t = peek();
    out->line = t.line;
    if (t.kind == Tok::kString) return string_value(out);
    if (t.kind == Tok::kNumber || (t.kind == Tok::kPunct && t.text == "-" && peek(1).kind == Tok::kNumber)) {
      return number_value(out);
    }
    if (t.kind == Tok::kPunct && t.text == "[") return list_value(depth, out);
    if (t.kind == Tok::kName) return name_value(depth, out);
    if (t.kind == Tok::kPunct && t.text == "{") return ParseError(at_line(t.line) + "dictionaries are not allowed");
    if (t.kind == Tok::kPunct && t.text == "(")
      return ParseError(at_line(t.line) + "parenthesised expressions and tuples are not allowed");
    return ParseError(at_line(t.line) + "expected a value but found " + describe(t));
  }

  // A string literal (at most 256 characters).
  Status string_value(Value* out) {
    const Token& t = peek();
    out->kind = Value::kString;
    out->text = next().text;
    if (out->text.size() > 256) return ParseError(at_line(t.line) + "string is too long (more than 256 characters)");
    return after_atom();
  }

  // A number literal, with its minus sign.
  Status number_value(Value* out) {
    const Token& t = peek();
    std::string spelling;
    if (t.kind == Tok::kPunct) {
      next();
      spelling = "-";
    }
    spelling += next().text;
    Status s = number(spelling, t.line, out);
    if (!s.ok()) return s;
    return after_atom();
  }

  // [value, ...]
  Status list_value(int depth, Value* out) {
    next();
    out->kind = Value::kList;
    while (!is_punct("]")) {
      Value item;
      Status s = expression(depth + 1, &item);
      if (!s.ok()) return s;
      out->items.push_back(std::move(item));
      if (is_punct(",")) {
        next();
      } else if (!is_punct("]")) {
        return ParseError(at_line(peek().line) + "expected ',' or ']' in a list but found " + describe(peek()));
      }
    }
    next();
    return after_atom();
  }

  // True, False, None, a call, or a name bound by an earlier `name = value`.
  Status name_value(int depth, Value* out) {
    const Token& t = peek();
    const std::string name = next().text;
    if (name == "True" || name == "False") {
      out->kind = Value::kBool;
      out->boolean = name == "True";
      return after_atom();
    }
    if (name == "None") {
      out->kind = Value::kNone;
      return after_atom();
    }
    if (is_forbidden_keyword(name)) return ParseError(at_line(t.line) + keyword_message(name));
    if (is_punct("(")) return call_value(depth, name, t.line, out);
    if (is_punct(".")) {
      return ParseError(at_line(t.line) + "attribute access ('" + name +
                        ".') is not allowed; call the MEO functions directly");
    }
    if (is_punct("[")) return ParseError(at_line(t.line) + "indexing ('" + name + "[...]') is not allowed");
    auto it = bindings_.find(name);
    if (it == bindings_.end()) {
      return ParseError(at_line(t.line) + "name '" + name + "' is not defined; use a string such as \"" + name + "\"");
    }
    *out = it->second;
    out->line = t.line;
    return after_atom();
  }

  // name(positional, ..., keyword=value, ...), from its '('.
  Status call_value(int depth, const std::string& name, int line, Value* out) {
    next();
    out->kind = Value::kCall;
    out->text = name;
    bool seen_keyword = false;
    while (!is_punct(")")) {
      if (peek().kind == Tok::kEnd || peek().kind == Tok::kNewline) {
        return ParseError(at_line(line) + "unclosed '(' in the call of " + name + "()");
      }
      Status s = argument(depth, name, line, &seen_keyword, out);
      if (!s.ok()) return s;
      if (is_punct(",")) {
        next();
      } else if (!is_punct(")")) {
        if (peek().kind == Tok::kEnd) {
          return ParseError(at_line(line) + "unclosed '(' in the call of " + name + "()");
        }
        if (peek().kind == Tok::kPunct && peek().text == ".") {
          return ParseError(at_line(peek().line) + "attribute access ('.') is not allowed");
        }
        if (peek().kind == Tok::kPunct && peek().text != "(") {
          return ParseError(at_line(peek().line) + "operators such as '" + peek().text +
                            "' are not allowed; write each value as a literal");
        }
        return ParseError(at_line(peek().line) + "expected ',' or ')' in " + name + "() but found " + describe(peek()));
      }
    }
    next();
    return after_atom();
  }

  // One argument of a call: `key=value` (each key once), or a value before any keyword.
  Status argument(int depth, const std::string& name, int line, bool* seen_keyword, Value* call) {
    if (peek().kind == Tok::kName && peek(1).kind == Tok::kPunct && peek(1).text == "=") {
      const std::string key = next().text;
      next();
      Value v;
      Status s = expression(depth + 1, &v);
      if (!s.ok()) return s;
      for (const auto& kw : call->kwargs) {
        if (kw.first == key)
          return ParseError(at_line(line) + "argument '" + key + "' is given twice in " + name + "()");
      }
      call->kwargs.emplace_back(key, std::move(v));
      *seen_keyword = true;
      return Status::Ok();
    }
    if (*seen_keyword) {
      return ParseError(at_line(peek().line) + "a positional argument follows a keyword argument in " + name + "()");
    }
    Value v;
    Status s = expression(depth + 1, &v);
    if (!s.ok()) return s;
    call->items.push_back(std::move(v));
    return Status::Ok();
  }

  // After a complete value, only separators may follow.
  Status after_atom() {
    const Token& t = peek();
    if (t.kind == Tok::kPunct && t.text == ".") {
      return ParseError(at_line(t.line) + "attribute access ('.') is not allowed; call the MEO functions directly");
    }
    if (t.kind == Tok::kPunct && t.text == "[")
      return ParseError(at_line(t.line) + "indexing ('[...]') is not allowed");
    if (t.kind == Tok::kPunct && t.text == "(") return ParseError(at_line(t.line) + "only MEO functions can be called");
    return Status::Ok();
  }

  Status number(const std::string& spelling, int line, Value* out) {
    for (char c : spelling) {
      if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-')) {
        return ParseError(at_line(line) + "'" + spelling + "' is not a decimal number");
      }
    }
    char* end = nullptr;
    const double v = std::strtod(spelling.c_str(), &end);
    if (end == spelling.c_str() || *end != '\0')
      return ParseError(at_line(line) + "'" + spelling + "' is not a number");
    if (!std::isfinite(v) || std::fabs(v) > 1e9) {
      return ParseError(at_line(line) + "the number " + spelling + " is out of range");
    }
    out->kind = Value::kNumber;
    out->number = v;
    out->text = spelling;
    return Status::Ok();
  }

  // ---- giving values meaning ----

  // Binds a call's arguments to parameter names (positional order, then keywords with aliases).
  Status bind(const Value& call, const std::vector<std::vector<std::string>>& params, size_t required,
              std::vector<const Value*>* out) {
    out->assign(params.size(), nullptr);
    if (call.items.size() > params.size()) {
      return InvalidArgument(at_line(call.line) + call.text + "() takes at most " + std::to_string(params.size()) +
                             " arguments but " + std::to_string(call.items.size()) + " were given");
    }
    for (size_t i = 0; i < call.items.size(); ++i) (*out)[i] = &call.items[i];
    for (const auto& kw : call.kwargs) {
      bool found = false;
      for (size_t p = 0; p < params.size() && !found; ++p) {
        for (const auto& alias : params[p]) {
          if (alias == kw.first) {
            if ((*out)[p]) {
              return InvalidArgument(at_line(call.line) + "argument '" + params[p][0] + "' is given twice in " +
                                     call.text + "()");
            }
            (*out)[p] = &kw.second;
            found = true;
            break;
          }
        }
      }
      if (!found) {
        std::vector<std::string> names;
        for (const auto& p : params) names.push_back(p[0]);
        return InvalidArgument(at_line(call.line) + call.text + "() has no argument '" + kw.first +
                               "'; its arguments are " + join(names));
      }
    }
    for (size_t p = 0; p < required; ++p) {
      if (!(*out)[p]) {
        return InvalidArgument(at_line(call.line) + call.text + "() is missing its argument '" + params[p][0] + "'");
      }
    }
    return Status::Ok();
  }

  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
    return s;
  }

  Status string_arg(const Value* v, const Value& call, const char* what, std::string* out) {
    if (v->kind != Value::kString) {
      return InvalidArgument(at_line(v->line) + call.text + "(): '" + what + "' must be a string, not " +
                             kind_name(v->kind));
    }
    *out = v->text;
    return Status::Ok();
  }

  Status bool_arg(const Value* v, const Value& call, bool* out) {
    if (!v) return Status::Ok();
    if (v->kind == Value::kBool) {
      *out = v->boolean;
      return Status::Ok();
    }
    if (v->kind == Value::kNumber && (v->number == 0 || v->number == 1)) {
      *out = v->number != 0;
      return Status::Ok();
    }
    return InvalidArgument(at_line(v->line) + call.text + "(): 'is_verb' must be True or False, not " +
                           kind_name(v->kind));
  }

  // occurrence=: "all", "playhead" or a whole number >= 1 (also as digits in a string); checked
  // further by the validator.
  Status occurrence_arg(const Value* v, const Value& call, std::string* out) {
    if (!v) return Status::Ok();
    if (v->kind == Value::kNumber) {
      if (v->number != std::floor(v->number) || v->number < 1 || v->number > 1000) {
        return InvalidArgument(at_line(v->line) + call.text + "(): occurrence=" + v->text +
                               " must be a whole number from 1 to 1000, \"all\" or \"playhead\"");
      }
      *out = std::to_string(static_cast<int>(v->number));
      return Status::Ok();
    }
    return string_arg(v, call, "occurrence", out);
  }

  Status time_expr(const Value& v, TimeExpr* out) {
    out->line = v.line;
    if (v.kind == Value::kString) {
      // A bare moment name is accepted as at_global_moment("...").
      out->fn = TimeFn::kGlobalMoment;
      out->moment = v.text;
      return Status::Ok();
    }
    if (v.kind == Value::kNumber) {
      return InvalidArgument(at_line(v.line) + "a time must be a time function such as at_frame(" + v.text +
                             "), not a bare number");
    }
    if (v.kind != Value::kCall) {
      return InvalidArgument(at_line(v.line) +
                             "a time must be a call of at_frame, at_global_moment, when_joint, "
                             "as_joint, before_joint, after_joint or get_current_frame, not " +
                             std::string(kind_name(v.kind)));
    }
    std::vector<const Value*> a;
    const std::string& fn = v.text;
    if (fn == "at_frame") return at_frame_time(v, out);
    if (fn == "at_global_moment") {
      Status s = bind(v, {{"moment", "event", "time"}, {"is_verb", "verb"}}, 1, &a);
      if (!s.ok()) return s;
      out->fn = TimeFn::kGlobalMoment;
      s = string_arg(a[0], v, "moment", &out->moment);
      if (!s.ok()) return s;
      return bool_arg(a[1], v, &out->is_verb);
    }
    if (fn == "get_current_frame") {
      Status s = bind(v, {{"is_verb", "verb"}}, 0, &a);
      if (!s.ok()) return s;
      out->fn = TimeFn::kCurrentFrame;
      return bool_arg(a[0], v, &out->is_verb);
    }
    return joint_time(v, out);
  }

  // at_frame(frame, is_verb=...): a whole frame number from 0 to 10000000 (digits in a string are
  // read as the number, with a warning).
  Status at_frame_time(const Value& v, TimeExpr* out) {
    std::vector<const Value*> a;
    Status s = bind(v, {{"frame", "n", "frame_index", "index"}, {"is_verb", "verb"}}, 1, &a);
    if (!s.ok()) return s;
    double f = 0;
    if (a[0]->kind == Value::kString && whole_number_text(a[0]->text)) {
      // The paper's interpreter reads at_frame("50") as int("50"): accepted, with a warning.
      f = a[0]->text.size() > 8 ? 1e8 : std::stod(a[0]->text);
      program_.warnings.push_back(at_line(v.line) + "at_frame(\"" + a[0]->text +
                                  "\"): the frame was given as a string; read as the number " + a[0]->text);
    } else if (a[0]->kind != Value::kNumber) {
      return InvalidArgument(at_line(v.line) + "at_frame(): the frame must be a whole number, not " +
                             kind_name(a[0]->kind) +
                             (a[0]->kind == Value::kString ? " \"" + a[0]->text + "\"" : std::string()));
    } else {
      f = a[0]->number;
    }
    if (f != std::floor(f))
      return InvalidArgument(at_line(v.line) + "at_frame(" + a[0]->text + "): the frame must be a whole number");
    if (f < 0 || f > 1e7) {
      return OutOfRange(at_line(v.line) + "at_frame(" + a[0]->text + "): the frame must be between 0 and 10000000");
    }
    out->fn = TimeFn::kAtFrame;
    out->frame = static_cast<long long>(f);
    return bool_arg(a[1], v, &out->is_verb);
  }

  // when_joint, as_joint, before_joint, after_joint (joint, moment, is_verb=..., occurrence=...).
  Status joint_time(const Value& v, TimeExpr* out) {
    static const std::map<std::string, TimeFn> joint_fns = {{"when_joint", TimeFn::kWhenJoint},
                                                            {"as_joint", TimeFn::kAsJoint},
                                                            {"before_joint", TimeFn::kBeforeJoint},
                                                            {"after_joint", TimeFn::kAfterJoint}};
    const std::string& fn = v.text;
    auto it = joint_fns.find(fn);
    if (it == joint_fns.end()) {
      return InvalidArgument(at_line(v.line) + "'" + fn +
                             "' is not a time function; use at_frame, at_global_moment, "
                             "when_joint, as_joint, before_joint, after_joint or get_current_frame");
    }
    std::vector<const Value*> a;
    Status s = bind(v,
                    {{"joint", "joint_name"},
                     {"moment", "event", "extremum"},
                     {"is_verb", "verb"},
                     {"occurrence", "occurrences", "which", "nth"}},
                    2, &a);
    if (!s.ok()) return s;
    out->fn = it->second;
    s = string_arg(a[0], v, "joint", &out->joint);
    if (!s.ok()) return s;
    s = string_arg(a[1], v, "moment", &out->moment);
    if (!s.ok()) return s;
    s = bool_arg(a[2], v, &out->is_verb);
    if (!s.ok()) return s;
    return occurrence_arg(a[3], v, &out->occurrence);
  }

  Status amount_arg(const Value* v, const Value& call, std::string* out) {
    if (!v) return Status::Ok();
    return string_arg(v, call, "amount", out);
  }

  Status call_statement(const Value& call) {
    const std::string& fn = call.text;
    if (fn == "load_motion" || fn == "save_motion") return motion_statement(call);
    if (fn.rfind("do_", 0) == 0 && !program_.save.empty()) {
      return InvalidArgument(at_line(call.line) + fn + "() comes after save_motion(); save the motion last");
    }
    if (fn.rfind("do_", 0) == 0 && program_.load.empty()) {
      return InvalidArgument(at_line(call.line) + fn + "() comes before load_motion(); load a motion first");
    }
    Op op;
    op.line = call.line;
    Status s = op_statement(call, &op);
    if (!s.ok()) return s;
    program_.ops.push_back(std::move(op));
    return Status::Ok();
  }

  // load_motion("motion_N") first, save_motion("motion_N") last, each once.
  Status motion_statement(const Value& call) {
    const std::string& fn = call.text;
    std::vector<const Value*> a;
    Status s = bind(call, {{"name", "motion", "motion_name"}}, 1, &a);
    if (!s.ok()) return s;
    std::string name;
    s = string_arg(a[0], call, "name", &name);
    if (!s.ok()) return s;
    if (!motion_index(name)) {
      return InvalidArgument(at_line(call.line) + fn + "(\"" + name + "\"): motion names are \"motion_N\", N a number");
    }
    std::string& slot = fn == "load_motion" ? program_.load : program_.save;
    if (!slot.empty()) return InvalidArgument(at_line(call.line) + fn + "() may appear only once");
    if (fn == "load_motion" && !program_.ops.empty()) {
      return InvalidArgument(at_line(call.line) + "load_motion() must come before the first edit");
    }
    if (fn == "load_motion") {
      program_.load_line = call.line;
    } else {
      program_.save_line = call.line;
    }
    slot = name;
    return Status::Ok();
  }

  // An MEO call's arguments into `op`; any other call is refused, naming the MEO functions.
  Status op_statement(const Value& call, Op* op) {
    const std::string& fn = call.text;
    if (fn == "do_rotate" || fn == "do_translate") return rotate_or_translate(call, op);
    if (fn == "do_relative_translate") return relative_translate(call, op);
    if (fn == "do_fix_joint") return fix_joint(call, op);
    if (fn == "do_change_speed") return change_speed(call, op);
    if (fn == "at_frame" || fn == "at_global_moment" || fn == "when_joint" || fn == "as_joint" ||
        fn == "before_joint" || fn == "after_joint" || fn == "get_current_frame") {
      return InvalidArgument(at_line(call.line) + fn + "() on its own does nothing; pass it as the time of an MEO");
    }
    return InvalidArgument(at_line(call.line) + "'" + fn +
                           "' is not an MEO function; the functions are load_motion, "
                           "save_motion, do_rotate, do_translate, do_relative_translate, "
                           "do_fix_joint and do_change_speed");
  }

  Status rotate_or_translate(const Value& call, Op* op) {
    std::vector<const Value*> a;
    op->kind = call.text == "do_rotate" ? OpKind::kRotate : OpKind::kTranslate;
    Status s = bind(call, {{"joint"}, {"direction"}, {"time", "frame", "at", "when"}, {"amount", "magnitude"}}, 3, &a);
    if (!s.ok()) return s;
    if (!(s = string_arg(a[0], call, "joint", &op->joint)).ok()) return s;
    if (!(s = string_arg(a[1], call, "direction", &op->direction)).ok()) return s;
    if (!(s = time_expr(*a[2], &op->time)).ok()) return s;
    if (!(s = amount_arg(a[3], call, &op->amount)).ok()) return s;
    swap_if_reversed(op);
    return Status::Ok();
  }

  Status relative_translate(const Value& call, Op* op) {
    std::vector<const Value*> a;
    op->kind = OpKind::kRelativeTranslate;
    Status s = bind(call,
                    {{"joint", "joint1", "joint_a"},
                     {"target", "joint2", "joint_b", "other_joint", "target_joint", "reference"},
                     {"direction", "relation"},
                     {"start_time", "start", "time", "frame"},
                     {"end_time", "end"},
                     {"amount", "magnitude"}},
                    4, &a);
    if (!s.ok()) return s;
    if (!(s = string_arg(a[0], call, "joint", &op->joint)).ok()) return s;
    if (!(s = string_arg(a[1], call, "target", &op->target)).ok()) return s;
    if (!(s = string_arg(a[2], call, "direction", &op->direction)).ok()) return s;
    if (!(s = interval(a[3], a[4], op)).ok()) return s;
    return amount_arg(a[5], call, &op->amount);
  }

  Status fix_joint(const Value& call, Op* op) {
    std::vector<const Value*> a;
    op->kind = OpKind::kFixJoint;
    Status s = bind(
        call, {{"joint"}, {"location", "target", "to"}, {"start_time", "start", "time"}, {"end_time", "end"}}, 3, &a);
    if (!s.ok()) return s;
    if (!(s = string_arg(a[0], call, "joint", &op->joint)).ok()) return s;
    if (!(s = string_arg(a[1], call, "location", &op->target)).ok()) return s;
    return interval(a[2], a[3], op);
  }

  Status change_speed(const Value& call, Op* op) {
    std::vector<const Value*> a;
    op->kind = OpKind::kChangeSpeed;
    Status s =
        bind(call, {{"speed"}, {"start_time", "start", "time"}, {"end_time", "end"}, {"amount", "magnitude"}}, 2, &a);
    if (!s.ok()) return s;
    if (!(s = string_arg(a[0], call, "speed", &op->speed)).ok()) return s;
    if (!(s = interval(a[1], a[2], op)).ok()) return s;
    return amount_arg(a[3], call, &op->amount);
  }

  Status interval(const Value* start, const Value* end, Op* op) {
    Status s = time_expr(*start, &op->time);
    if (!s.ok()) return s;
    if (end && end->kind != Value::kNone) {
      TimeExpr e;
      s = time_expr(*end, &e);
      if (!s.ok()) return s;
      op->end = e;
    }
    return Status::Ok();
  }

  // The paper's figures sometimes put the direction first: do_rotate("abduct", "right_shoulder", ...).
  static void swap_if_reversed(Op* op) {
    if (canonical_joint(op->joint) < 0 && canonical_joint(op->direction) >= 0) std::swap(op->joint, op->direction);
  }

  std::vector<Token> t_;
  size_t pos_ = 0;
  ParseLimits limits_;
  Program program_;
  std::map<std::string, Value> bindings_;
  Status err_;
};

int indent_of(const std::string& line) {
  int n = 0;
  for (char c : line) {
    if (c == ' ') {
      ++n;
    } else if (c == '\t') {
      n += 8 - n % 8;
    } else {
      break;
    }
  }
  return n;
}

bool blank_or_comment(const std::string& line) {
  for (char c : line) {
    if (c == '#') return true;
    if (c != ' ' && c != '\t' && c != '\r') return false;
  }
  return true;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  std::string l;
  while (std::getline(ss, l)) lines.push_back(l);
  return lines;
}

// The def and its indented body; `first_line` receives its 1-based line within `text`.
std::string def_region(const std::string& text, int* first_line) {
  const auto lines = split_lines(text);
  size_t start = lines.size();
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    const size_t p = l.find_first_not_of(" \t");
    if (p != std::string::npos && l.compare(p, 4, "def ") == 0) {
      start = i;
      break;
    }
  }
  if (start == lines.size()) {
    *first_line = 1;
    return text;
  }
  const int base = indent_of(lines[start]);
  std::string out = lines[start] + "\n";
  // A def whose parentheses span lines: keep going until the header's ':' line.
  size_t i = start + 1;
  for (; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (!blank_or_comment(l) && indent_of(l) <= base) break;
    out += l + "\n";
  }
  *first_line = static_cast<int>(start) + 1;
  return out;
}

}  // namespace

std::string extract_program_text(const std::string& reply) {
  if (reply.find("```") == std::string::npos) return reply;
  const auto lines = split_lines(reply);
  std::string first_block;
  bool have_first = false;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find("```") == std::string::npos) continue;
    std::string block;
    size_t j = i + 1;
    for (; j < lines.size() && lines[j].find("```") == std::string::npos; ++j) block += lines[j] + "\n";
    if (block.find("def ") != std::string::npos) return block;
    if (!have_first) {
      first_block = block;
      have_first = true;
    }
    i = j;
  }
  return have_first ? first_block : reply;
}

Expected<Program> parse_program_syntax(const std::string& text, const ParseLimits& limits) {
  // Checked first, before anything is copied or tokenized (docs/LIMITS.md).
  if (limits.max_bytes > 0 && text.size() > limits.max_bytes) {
    return ParseError("the program is too long (" + std::to_string(text.size()) + " bytes; the limit is " +
                      std::to_string(limits.max_bytes) + ")");
  }
  if (limits.max_bytes == 0 && static_cast<double>(text.size()) > static_cast<double>(meo::limits().program_bytes)) {
    const Status s =
        limit_exceeded("program_bytes", "the program is too long: bytes", static_cast<double>(text.size()));
    return ParseError(s.message());
  }
  if (text.find('\0') != std::string::npos) return ParseError("the program contains a NUL byte");
  int first_line = 1;
  const std::string region = def_region(extract_program_text(text), &first_line);
  auto tokens = detail::tokenize(region, first_line);
  if (!tokens.ok()) return tokens.status();
  Parser parser(std::move(tokens.value()), limits);
  return parser.parse();
}

Expected<Program> parse_program(const std::string& text, const ParseLimits& limits) {
  auto p = parse_program_syntax(text, limits);
  if (!p.ok()) return p;
  normalize_program(&p.value());
  Status s = validate_program(*p);
  if (!s.ok()) return s;
  return p;
}

}  // namespace meo::program
