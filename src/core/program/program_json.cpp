#include "meo/core/program/program_json.hpp"

#include <nlohmann/json.hpp>

#include "meo/core/limits.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/program/validator.hpp"

namespace meo::program {
namespace {

using nlohmann::json;

const char* op_key(OpKind k) {
  switch (k) {
    case OpKind::kRotate:
      return "rotate";
    case OpKind::kTranslate:
      return "translate";
    case OpKind::kRelativeTranslate:
      return "relative_translate";
    case OpKind::kFixJoint:
      return "fix_joint";
    case OpKind::kChangeSpeed:
      return "change_speed";
  }
  return "?";
}

json time_json(const TimeExpr& t) {
  json j = {{"fn", time_fn_name(t.fn)}};
  if (t.fn == TimeFn::kAtFrame) j["frame"] = t.frame;
  if (t.fn == TimeFn::kGlobalMoment) j["moment"] = t.moment;
  if (t.fn >= TimeFn::kWhenJoint && t.fn <= TimeFn::kAfterJoint) {
    j["joint"] = t.joint;
    j["moment"] = t.moment;
    if (!t.occurrence.empty()) j["occurrence"] = t.occurrence;
  }
  j["is_verb"] = t.is_verb;
  return j;
}

Status str_field(const json& j, const char* key, const std::string& where, std::string* out, bool required = true) {
  auto it = j.find(key);
  if (it == j.end()) {
    if (required) return InvalidArgument(where + "missing \"" + key + "\"");
    return Status::Ok();
  }
  if (!it->is_string()) return InvalidArgument(where + "\"" + key + "\" must be a string");
  *out = it->get<std::string>();
  if (out->size() > 256) return InvalidArgument(where + "\"" + key + "\" is too long");
  // A control character (\u0000 above all) would cut or garble every later message that names the
  // string; refuse it here, shown escaped.
  for (const char c : *out) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      return InvalidArgument(where + "\"" + key + "\" contains a control character: " +
                             json(*out).dump(-1, ' ', false, json::error_handler_t::replace));
    }
  }
  return Status::Ok();
}

Status time_from(const json& j, const std::string& where, TimeExpr* t) {
  if (!j.is_object())
    return InvalidArgument(where + "a time must be an object such as {\"fn\":\"at_frame\",\"frame\":0}");
  std::string fn;
  Status s = str_field(j, "fn", where, &fn);
  if (!s.ok()) return s;
  static const TimeFn all[] = {TimeFn::kAtFrame,     TimeFn::kGlobalMoment, TimeFn::kWhenJoint,   TimeFn::kAsJoint,
                               TimeFn::kBeforeJoint, TimeFn::kAfterJoint,   TimeFn::kCurrentFrame};
  bool found = false;
  for (TimeFn f : all) {
    if (fn == time_fn_name(f)) {
      t->fn = f;
      found = true;
    }
  }
  if (!found) return InvalidArgument(where + "\"" + fn + "\" is not a time function");
  if (t->fn == TimeFn::kAtFrame) {
    auto it = j.find("frame");
    if (it == j.end() || !it->is_number_integer())
      return InvalidArgument(where + "at_frame needs an integer \"frame\"");
    // The number as given: 2^64-1 is an unsigned integer to nlohmann and would read as -1 signed.
    const bool in_range = it->is_number_unsigned() ? it->get<unsigned long long>() <= 10000000ULL
                                                   : it->get<long long>() >= 0 && it->get<long long>() <= 10000000;
    if (!in_range) return OutOfRange(where + "frame " + it->dump() + " is out of range (0 to 10000000)");
    t->frame = it->get<long long>();
  }
  if (t->fn == TimeFn::kGlobalMoment || (t->fn >= TimeFn::kWhenJoint && t->fn <= TimeFn::kAfterJoint)) {
    s = str_field(j, "moment", where, &t->moment);
    if (!s.ok()) return s;
  }
  if (t->fn >= TimeFn::kWhenJoint && t->fn <= TimeFn::kAfterJoint) {
    s = str_field(j, "joint", where, &t->joint);
    if (!s.ok()) return s;
  }
  if (auto o = j.find("occurrence"); o != j.end()) {
    if (o->is_number_integer() && o->get<long long>() >= 1 && o->get<long long>() <= 1000) {
      t->occurrence = std::to_string(o->get<long long>());
    } else if (o->is_string()) {
      t->occurrence = o->get<std::string>();
    } else {
      return InvalidArgument(where + "\"occurrence\" must be \"all\", \"playhead\" or a number from 1 to 1000");
    }
  }
  auto v = j.find("is_verb");
  if (v != j.end()) {
    if (!v->is_boolean()) return InvalidArgument(where + "\"is_verb\" must be true or false");
    t->is_verb = v->get<bool>();
  }
  return Status::Ok();
}

}  // namespace

std::string program_to_json(const Program& p, int indent) {
  json ops = json::array();
  for (const Op& op : p.ops) {
    json o = {{"op", op_key(op.kind)}};
    if (op.kind != OpKind::kChangeSpeed) o["joint"] = op.joint;
    if (op.kind == OpKind::kRotate || op.kind == OpKind::kTranslate || op.kind == OpKind::kRelativeTranslate) {
      o["direction"] = op.direction;
    }
    if (op.kind == OpKind::kRelativeTranslate) o["target"] = op.target;
    if (op.kind == OpKind::kFixJoint) o["location"] = op.target;
    if (op.kind == OpKind::kChangeSpeed) o["speed"] = op.speed;
    if (is_interval_op(op.kind)) {
      o["start"] = time_json(op.time);
      if (op.end) o["end"] = time_json(*op.end);
    } else {
      o["time"] = time_json(op.time);
    }
    if (op.kind != OpKind::kFixJoint) o["amount"] = op.amount;
    ops.push_back(o);
  }
  json j = {{"format", "meo-program"}, {"version", 1}, {"load", p.load}, {"save", p.save}, {"ops", ops}};
  return j.dump(indent);
}

namespace {

Expected<Program> program_from_json_unguarded(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    return ParseError(std::string("program JSON: ") + e.what());
  }
  if (!j.is_object()) return InvalidArgument("program JSON: the top level must be an object");
  std::string format;
  Status s = str_field(j, "format", "program JSON: ", &format);
  if (!s.ok()) return s;
  if (format != "meo-program") return InvalidArgument("program JSON: \"format\" must be \"meo-program\"");
  auto ver = j.find("version");
  if (ver == j.end() || !ver->is_number_integer() || ver->get<long long>() != 1) {
    return Unsupported("program JSON: only \"version\": 1 is understood");
  }
  Program p;
  if (!(s = str_field(j, "load", "program JSON: ", &p.load)).ok()) return s;
  if (!(s = str_field(j, "save", "program JSON: ", &p.save)).ok()) return s;
  auto ops = j.find("ops");
  if (ops == j.end() || !ops->is_array()) return InvalidArgument("program JSON: \"ops\" must be an array");
  if (ops->size() > 64) return InvalidArgument("program JSON: too many ops (the limit is 64)");
  int index = 0;
  for (const json& o : *ops) {
    const std::string where = "program JSON: ops[" + std::to_string(index++) + "]: ";
    if (!o.is_object()) return InvalidArgument(where + "must be an object");
    std::string kind;
    if (!(s = str_field(o, "op", where, &kind)).ok()) return s;
    Op op;
    if (kind == "rotate") {
      op.kind = OpKind::kRotate;
    } else if (kind == "translate") {
      op.kind = OpKind::kTranslate;
    } else if (kind == "relative_translate") {
      op.kind = OpKind::kRelativeTranslate;
    } else if (kind == "fix_joint") {
      op.kind = OpKind::kFixJoint;
    } else if (kind == "change_speed") {
      op.kind = OpKind::kChangeSpeed;
    } else {
      return InvalidArgument(where + "\"" + kind +
                             "\" is not an op; use rotate, translate, relative_translate, fix_joint or change_speed");
    }
    if (op.kind != OpKind::kChangeSpeed && !(s = str_field(o, "joint", where, &op.joint)).ok()) return s;
    if ((op.kind == OpKind::kRotate || op.kind == OpKind::kTranslate || op.kind == OpKind::kRelativeTranslate) &&
        !(s = str_field(o, "direction", where, &op.direction)).ok()) {
      return s;
    }
    if (op.kind == OpKind::kRelativeTranslate && !(s = str_field(o, "target", where, &op.target)).ok()) return s;
    if (op.kind == OpKind::kFixJoint && !(s = str_field(o, "location", where, &op.target)).ok()) return s;
    if (op.kind == OpKind::kChangeSpeed && !(s = str_field(o, "speed", where, &op.speed)).ok()) return s;
    if (!(s = str_field(o, "amount", where, &op.amount, false)).ok()) return s;
    const char* time_key = is_interval_op(op.kind) ? "start" : "time";
    auto t = o.find(time_key);
    if (t == o.end()) return InvalidArgument(where + "missing \"" + time_key + "\"");
    if (!(s = time_from(*t, where + time_key + ": ", &op.time)).ok()) return s;
    auto e = o.find("end");
    if (e != o.end() && !e->is_null()) {
      if (!is_interval_op(op.kind)) return InvalidArgument(where + "\"end\" is only for interval ops");
      TimeExpr end;
      if (!(s = time_from(*e, where + "end: ", &end)).ok()) return s;
      op.end = end;
    }
    p.ops.push_back(std::move(op));
  }
  normalize_program(&p);
  s = validate_program(p);
  if (!s.ok()) return s;
  return p;
}

}  // namespace

Expected<Program> program_from_json(const std::string& text) {
  // The size first, before nlohmann builds a document of it (docs/LIMITS.md).
  if (static_cast<double>(text.size()) > static_cast<double>(meo::limits().program_bytes)) {
    return ParseError(
        limit_exceeded("program_bytes", "program JSON is too long: bytes", static_cast<double>(text.size())).message());
  }
  // nlohmann reports some bad documents (numbers out of range, ...) by exceptions of other types.
  try {
    return program_from_json_unguarded(text);
  } catch (const json::exception& e) {
    return ParseError(std::string("program JSON: ") + e.what());
  }
}

Expected<Program> parse_any(const std::string& text) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') return program_from_json(text);
  return parse_program(text);
}

}  // namespace meo::program
