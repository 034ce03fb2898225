// The GBNF grammar of meo/llm/program_grammar.hpp: a JSON schema of the program form turned into rules.
#include "meo/llm/program_grammar.hpp"

#include <cctype>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "meo/llm/program_schema.hpp"

namespace meo::llm {
namespace {

using json = nlohmann::ordered_json;

// The JSON text `s` as a GBNF string literal ("\"rotate\"").
std::string literal(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string json_literal(const std::string& word) { return literal(json(word).dump()); }

// A rule name from a property name: GBNF names are letters, digits and '-'.
std::string rule_name(std::string key) {
  for (char& c : key) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '-';
  }
  return key;
}

class GbnfWriter {
 public:
  explicit GbnfWriter(const json& schema) : root_(schema) {}

  std::string write() {
    const std::string top = rule_for(root_, "root");
    if (top != "root") add("root", top);
    // "root" first (the start rule, as llama.cpp's own grammars are written), then the rest in the
    // order they were made.
    std::string out, rest;
    for (const auto& [name, body] : rules_) (name == "root" ? out : rest) += name + " ::= " + body + "\n";
    out += rest;
    // Bounded whitespace, as llama.cpp's own json.gbnf has it: a model held to the grammar cannot
    // fill its reply with blanks (a space, or a line break and at most 20 blanks of indent).
    out += "ws ::= ( \" \" | \"\\n\" indent )?\n";
    out += "indent ::=";
    for (int i = 0; i < 20; ++i) out += " [ \\t]?";
    out += "\n";
    out +=
        "string ::= \"\\\"\" ( [^\"\\\\\\x7F\\x00-\\x1F] | \"\\\\\" ( [\"\\\\/bfnrt] | \"u\" [0-9a-fA-F] "
        "[0-9a-fA-F] [0-9a-fA-F] [0-9a-fA-F] ) )* \"\\\"\"\n";
    out += "integer ::= \"-\"? [0-9]+\n";
    out += "boolean ::= \"true\" | \"false\"\n";
    out += "null ::= \"null\"\n";
    return out;
  }

 private:
  void add(const std::string& name, const std::string& body) { rules_.emplace_back(name, body); }

  // The name of a rule matching `s` (a new rule `name` unless `s` is a primitive or a known $ref).
  std::string rule_for(const json& s, const std::string& name) {
    if (s.contains("$ref")) return ref(s["$ref"].get<std::string>());
    if (s.contains("enum")) {
      std::string body;
      for (const auto& w : s["enum"]) body += (body.empty() ? "" : " | ") + json_literal(w.get<std::string>());
      add(name, body);
      return name;
    }
    if (s.contains("anyOf")) {
      std::string body;
      int i = 0;
      for (const auto& branch : s["anyOf"]) {
        body += (body.empty() ? "" : " | ") + rule_for(branch, name + "-" + std::to_string(i++));
      }
      add(name, body);
      return name;
    }
    const std::string type = s.value("type", "");
    if (type == "string" || type == "integer" || type == "boolean" || type == "null") return type;
    if (type == "array") {
      const std::string item = rule_for(s.at("items"), name + "-item");
      add(name, "\"[\" ws ( " + item + " ( ws \",\" ws " + item + " )* )? ws \"]\"");
      return name;
    }
    if (type == "object") return object(s, name);
    throw std::invalid_argument("schema_to_gbnf: no rule for " + s.dump().substr(0, 80));
  }

  // Every property, in the schema's order (strict schemas require them all and allow no others).
  std::string object(const json& s, const std::string& name) {
    std::string body = "\"{\" ws";
    bool first = true;
    for (auto it = s.at("properties").begin(); it != s.at("properties").end(); ++it) {
      const std::string value = rule_for(it.value(), name + "-" + rule_name(it.key()));
      body += std::string(first ? "" : " \",\" ws") + " " + json_literal(it.key()) + " ws \":\" ws " + value + " ws";
      first = false;
    }
    add(name, body + " \"}\"");
    return name;
  }

  std::string ref(const std::string& path) {
    const std::string prefix = "#/$defs/";
    if (path.rfind(prefix, 0) != 0)
      throw std::invalid_argument("schema_to_gbnf: $ref \"" + path + "\" is not in $defs");
    const std::string key = path.substr(prefix.size());
    auto it = refs_.find(key);
    if (it != refs_.end()) return it->second;
    const std::string name = "def-" + rule_name(key);
    refs_[key] = name;  // before the body, so a recursive definition refers to itself
    // A definition that is a primitive or another $ref gives another rule's name: alias it.
    const std::string made = rule_for(root_.at("$defs").at(key), name);
    if (made != name) add(name, made);
    return name;
  }

  const json& root_;
  std::vector<std::pair<std::string, std::string>> rules_;
  std::map<std::string, std::string> refs_;
};

}  // namespace

std::string schema_to_gbnf(const std::string& schema_json) {
  const json schema = json::parse(schema_json);
  return GbnfWriter(schema).write();
}

const std::string& program_grammar_gbnf() {
  static const std::string grammar = schema_to_gbnf(program_schema_json());
  return grammar;
}

}  // namespace meo::llm
