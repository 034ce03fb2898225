// The reply reader of meo/llm/reply_reader.hpp.
#include "meo/llm/reply_reader.hpp"

#include <cctype>
#include <nlohmann/json.hpp>
#include <vector>

#include "meo/core/program/parser.hpp"
#include "meo/core/program/program_json.hpp"
#include "meo/core/program/validator.hpp"

namespace meo::llm {
namespace {

using nlohmann::json;
using Kind = ReplyReading::Kind;

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// One line, at most `limit` characters, for messages that quote the model.
std::string quote(const std::string& s, size_t limit = 300) {
  std::string out;
  bool space = false;
  for (char c : trim(s)) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    if (c == ' ' && space) continue;
    space = c == ' ';
    out += c;
  }
  if (out.size() > limit) out = out.substr(0, limit) + "...";
  return out;
}

ReplyReading invalid(std::string message) {
  ReplyReading r;
  r.kind = Kind::kInvalid;
  r.message = std::move(message);
  return r;
}

struct Candidate {
  bool json = false;
  std::string text;
};

// Lines that start a Python function.
int count_defs(const std::string& text) {
  int n = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = trim(text.substr(pos, end - pos));
    if (line.rfind("def ", 0) == 0 && line.find('(') != std::string::npos) ++n;
    pos = end + 1;
  }
  return n;
}

struct Fence {
  std::string lang, body;
};

std::vector<Fence> fences(const std::string& text) {
  std::vector<Fence> out;
  size_t pos = 0;
  while ((pos = text.find("```", pos)) != std::string::npos) {
    const size_t line_end = text.find('\n', pos);
    if (line_end == std::string::npos) break;
    const size_t close = text.find("```", line_end);
    Fence f;
    f.lang = lower(trim(text.substr(pos + 3, line_end - pos - 3)));
    f.body = text.substr(line_end + 1, close == std::string::npos ? std::string::npos : close - line_end - 1);
    out.push_back(f);
    if (close == std::string::npos) break;
    pos = close + 3;
  }
  return out;
}

// Top-level {...} spans of `text` (strings and escapes respected).
std::vector<std::string> json_objects(const std::string& text) {
  std::vector<std::string> out;
  int depth = 0;
  bool in_string = false, escaped = false;
  size_t start = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"' && depth > 0) {
      in_string = true;
    } else if (c == '{') {
      if (depth++ == 0) start = i;
    } else if (c == '}' && depth > 0 && --depth == 0) {
      out.push_back(text.substr(start, i - start + 1));
    }
  }
  return out;
}

// A JSON object that is an answer (not an example value in prose).
bool is_answer(const std::string& text) {
  try {
    const json j = json::parse(text);
    return j.is_object() && (j.contains("ops") || j.contains("kind") || j.contains("format"));
  } catch (const json::exception&) {
    return false;
  }
}

// Removes nulls from objects, recursively: strict schemas send null for every optional field.
json without_nulls(const json& j) {
  if (j.is_object()) {
    json out = json::object();
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!it.value().is_null()) out[it.key()] = without_nulls(it.value());
    }
    return out;
  }
  if (j.is_array()) {
    json out = json::array();
    for (const json& v : j) out.push_back(without_nulls(v));
    return out;
  }
  return j;
}

std::string string_field(const json& j, const char* key) {
  auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : "";
}

ReplyReading restore_of(const std::string& load, const std::string& save, std::string reasoning) {
  const auto index = program::motion_index(load);
  if (!index) {
    return invalid("an undo or restore must load the motion to go back to, as \"motion_N\"; got \"" + quote(load, 60) +
                   "\"");
  }
  ReplyReading r;
  r.kind = Kind::kRestore;
  r.restore = *index;
  r.restore_save = save;
  r.reasoning = std::move(reasoning);
  return r;
}

ReplyReading read_json(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    return invalid(std::string("the JSON of the reply does not parse: ") + e.what());
  }
  if (!j.is_object()) return invalid("the JSON of the reply must be one object");
  const std::string reasoning = quote(string_field(j, "reasoning"), 600);
  std::string kind = lower(string_field(j, "kind"));
  std::string message = string_field(j, "message");
  if (message.empty()) message = string_field(j, "reason");
  if (message.empty()) message = string_field(j, "question");
  ReplyReading r;
  r.json = true;
  r.reasoning = reasoning;
  if (kind == "not_understood" || kind == "question") {
    r.kind = kind == "question" ? Kind::kQuestion : Kind::kNotUnderstood;
    r.message = quote(message.empty() ? reasoning : message, 400);
    if (r.message.empty()) r.message = kind == "question" ? "(the model asked a question without text)" : "";
    return r;
  }
  if (!kind.empty() && kind != "program" && kind != "undo" && kind != "restore") {
    return invalid("\"kind\" must be program, undo, restore, not_understood or question; got \"" + quote(kind, 40) +
                   "\"");
  }
  const json ops = j.value("ops", json::array());
  if (kind == "undo" && string_field(j, "load").empty()) {
    // "undo" without a motion: the translator takes Session::undo_target().
    r.kind = Kind::kRestore;
    r.undo_target = true;
    r.restore_save = string_field(j, "save");
    return r;
  }
  if (kind == "undo" || kind == "restore" || (ops.is_array() && ops.empty() && j.contains("load"))) {
    return restore_of(string_field(j, "load"), string_field(j, "save"), reasoning);
  }
  json p = without_nulls(j);
  if (!p.contains("format")) {
    p = {{"format", "meo-program"},
         {"version", 1},
         {"load", p.value("load", json())},
         {"save", p.value("save", json())},
         {"ops", p.value("ops", json())}};
    p = without_nulls(p);
  }
  auto program = program::program_from_json(p.dump());
  if (!program.ok()) return invalid(program.status().message());
  r.kind = Kind::kProgram;
  r.program = std::move(program).value();
  return r;
}

// The comments of a Python program, one line.
std::string comments(const std::string& code) {
  std::string out;
  size_t pos = 0;
  while (pos < code.size()) {
    size_t end = code.find('\n', pos);
    if (end == std::string::npos) end = code.size();
    const std::string line = trim(code.substr(pos, end - pos));
    if (line.rfind('#', 0) == 0) out += (out.empty() ? "" : " ") + trim(line.substr(1));
    pos = end + 1;
  }
  return quote(out, 600);
}

ReplyReading read_python(const std::string& text) {
  auto syntax = program::parse_program_syntax(text);
  if (!syntax.ok()) return invalid(syntax.status().message());
  const std::string why = comments(program::extract_program_text(text));
  if (syntax->ops.empty() && !syntax->load.empty()) return restore_of(syntax->load, syntax->save, why);
  auto p = program::parse_program(text);
  if (!p.ok()) return invalid(p.status().message());
  ReplyReading r;
  r.kind = Kind::kProgram;
  r.program = std::move(p).value();
  r.reasoning = why;
  return r;
}

bool starts_with_word(const std::string& text, const std::string& word) {
  const std::string l = lower(text);
  return l.rfind(word, 0) == 0;
}

// The words of a reply with no program: fence lines dropped and "# " taken off comment lines, so a
// refusal written as a comment in a ```python block reads like one in prose.
std::string prose_of(const std::string& text) {
  std::string out;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    if (line.rfind("```", 0) == 0) continue;
    while (!line.empty() && line[0] == '#') line = trim(line.substr(1));
    if (!line.empty()) out += (out.empty() ? "" : "\n") + line;
  }
  return out;
}

// Prose with no program: a refusal, a question, or neither.
ReplyReading read_prose(const std::string& reply) {
  const std::string text = prose_of(reply);
  if (text.empty()) return invalid("the reply holds no program; reply with one program");
  const std::string l = lower(text);
  ReplyReading r;
  // "NOT_UNDERSTOOD: reason" and "QUESTION: ..." (the prompt's words for them).
  for (const std::string tag : {"not_understood", "not understood", "question"}) {
    if (!starts_with_word(text, tag)) continue;
    std::string rest = trim(text.substr(tag.size()));
    if (!rest.empty() && (rest[0] == ':' || rest[0] == '-')) rest = trim(rest.substr(1));
    r.kind = tag == "question" ? Kind::kQuestion : Kind::kNotUnderstood;
    r.message = quote(rest.empty() ? text : rest);
    return r;
  }
  static const char* const kRefusals[] = {
      "sorry",           "i can\u2019t",     "i can't",           "i cannot",        "i can not",
      "i'm unable",      "i am unable",      "unable to",         "not possible",    "isn't possible",
      "is not possible", "don't understand", "do not understand", "not sure what",   "no way to",
      "can't be",        "cannot be",        "not supported",     "doesn't support", "does not support"};
  for (const char* k : kRefusals) {
    if (l.find(k) != std::string::npos) {
      r.kind = Kind::kNotUnderstood;
      r.message = quote(text);
      return r;
    }
  }
  if (!text.empty() && text.back() == '?') {
    r.kind = Kind::kQuestion;
    r.message = quote(text);
    return r;
  }
  return invalid("the reply holds no program: \"" + quote(text, 120) +
                 "\". Reply with one program, or say what you did not understand.");
}

}  // namespace

std::string strip_think(const std::string& in) {
  std::string s = in;
  for (const auto& [open, close] : {std::pair<std::string, std::string>{"<think>", "</think>"},
                                    std::pair<std::string, std::string>{"<thinking>", "</thinking>"}}) {
    // A server that strips the opening tag leaves "draft...</think> answer".
    const size_t first_close = s.find(close);
    const size_t first_open = s.find(open);
    if (first_close != std::string::npos && (first_open == std::string::npos || first_open > first_close)) {
      s = s.substr(first_close + close.size());
    }
    size_t pos;
    while ((pos = s.find(open)) != std::string::npos) {
      const size_t end = s.find(close, pos);
      if (end == std::string::npos) {
        s = s.substr(0, pos);  // unclosed: the rest is thinking
        break;
      }
      s.erase(pos, end + close.size() - pos);
    }
  }
  return s;
}

ReplyReading read_reply_text(const std::string& content) {
  const std::string text = trim(strip_think(content));
  if (text.empty()) {
    return invalid(trim(content).empty() ? "the reply was empty; reply with one program"
                                         : "the reply held only a <think> block and no answer; reply with one program");
  }
  std::vector<Candidate> found;
  int defs = 0;
  for (const Fence& f : fences(text)) {
    const std::string body = trim(f.body);
    if (count_defs(body) > 0) {
      defs += count_defs(body);
      found.push_back({false, f.body});
    } else if (!body.empty() && body[0] == '{' && is_answer(body)) {
      found.push_back({true, body});
    }
  }
  if (found.empty()) {
    defs = count_defs(text);
    if (defs > 0) {
      found.push_back({false, text});
    } else {
      for (const std::string& o : json_objects(text)) {
        if (is_answer(o)) found.push_back({true, o});
      }
      if (found.empty() && text[0] == '{') found.push_back({true, text});  // bad JSON: its parse error goes back
    }
  }
  const int programs = std::max(static_cast<int>(found.size()), defs);
  if (programs > 1) {
    return invalid("the reply holds " + std::to_string(programs) +
                   " programs; reply with exactly one program, the one that makes the edit");
  }
  if (found.empty()) return read_prose(text);
  return found[0].json ? read_json(found[0].text) : read_python(found[0].text);
}

ReplyReading read_reply(const ChatReply& reply) {
  if (reply.finish_reason == "length") {
    ReplyReading r = invalid(
        "the reply was cut off at the token limit (finish_reason \"length\") before it ended; reply again, shorter: "
        "brief reasoning and one program");
    r.truncated = true;
    return r;
  }
  if (!reply.has_content || trim(reply.content).empty()) {
    if (reply.tool_calls > 0) {
      return invalid("the reply called a tool (" + quote(reply.tool_call_text, 120) +
                     ") instead of answering; there are no tools: reply with the program as text");
    }
    if (!reply.has_content) return invalid("the reply had no text (content null); reply with one program");
  }
  return read_reply_text(reply.content);
}

}  // namespace meo::llm
