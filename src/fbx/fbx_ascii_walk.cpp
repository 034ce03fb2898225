// The ASCII FBX element tree, walked in one pass with an explicit stack of scopes (meo/fbx/fbx_prescan.hpp;
// docs/LIMITS.md, "FBX files"). Tokens are split as Assimp's ASCII tokenizer splits them (';' comments to
// the line's end, double-quoted strings, '{' '}' ',' alone, a word before ':' a key), and elements
// are a key, its values and an optional '{...}' scope, as Assimp's parser groups them. Assimp
// reserves an array by its "*N" before reading its "a:" values, so N may not exceed those values.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>

#include "fbx_records.hpp"

namespace meo::fbx {
namespace {

enum class Token { kKey, kData, kOpen, kClose, kComma };

class AsciiWalk {
 public:
  AsciiWalk(const std::string& path, const Limits& lim, FbxGraph* graph, FbxCensus* census)
      : path_(path), lim_(lim), graph_(graph), census_(census) {}

  // One token; false when the walk ends (a refusal is in status(), or Assimp would fail here).
  bool take(Token t, std::string_view text, size_t line) {
    switch (t) {
      case Token::kKey:
        if (!finish()) return false;
        element_ = Element{true, std::string(text), {}, 0, -1, 0, 0};
        return true;
      case Token::kData:
        if (!element_.active) return false;  // Assimp: "expected TOK_KEY"
        if (++element_.tokens == 1 && !text.empty() && text[0] == '*') element_.declared = dimension(text);
        if (element_.values.size() < 3) element_.values.push_back(fbx_id_text(text));
        if (in_curve_values() && !curve_value(text, line)) return false;
        return true;
      case Token::kComma:
        return true;
      case Token::kOpen: {
        if (!element_.active) return false;
        const int64_t depth = static_cast<int64_t>(scopes_.size()) + 1;
        census_->record_depth = std::max(census_->record_depth, depth);
        if (depth > lim_.node_depth) {
          status_ = limit_exceeded("node_depth",
                                   path_ + ": the FBX scopes nest too deeply (at line " + std::to_string(line) + ")",
                                   static_cast<double>(depth));
          return false;
        }
        report();
        scopes_.push_back(Scope{element_.key, element_.declared, 0, false, line});
        element_ = {};
        return true;
      }
      case Token::kClose: {
        if (!finish() || scopes_.empty()) return false;
        const Scope s = scopes_.back();
        scopes_.pop_back();
        if (s.declared > s.held) return refuse_array(s.key, s.declared, s.held, s.line);
        return true;
      }
    }
    return false;
  }

  // The end of the text: the last element is finished (a top-level element needs no brace).
  void end() { finish(); }
  const Status& status() const { return status_; }

 private:
  struct Element {
    bool active = false;
    std::string key;
    std::vector<std::string> values;
    int64_t tokens = 0;
    int64_t declared = -1;
    double steps = 0, last = 0;  // an AnimationCurve's values: the keys Assimp adds (fbx_records.hpp)
  };

  // The "a:" of an AnimationCurve's KeyValueFloat / KeyValueDouble.
  bool in_curve_values() const {
    const size_t n = scopes_.size();
    return element_.key == "a" && n >= 2 && scopes_[n - 2].key == "AnimationCurve" &&
           (scopes_[n - 1].key == "KeyValueFloat" || scopes_[n - 1].key == "KeyValueDouble");
  }

  // One of those values: one key per further 180 of its step from the one before; a value that is
  // not a finite number is refused (Assimp's converter would add keys without end).
  bool curve_value(std::string_view text, size_t line) {
    const double v = std::strtod(std::string(text).c_str(), nullptr);
    if (!std::isfinite(v)) {
      status_ =
          ParseError(path_ + ":" + std::to_string(line) + ": an FBX animation curve holds a value that is not finite");
      return false;
    }
    if (element_.tokens > 1) element_.steps += assimp_added_keys(element_.last, v);
    element_.last = v;
    return true;
  }
  struct Scope {
    std::string key;
    int64_t declared;  // the "*N" of the element that opened it, else -1
    int64_t held;      // values of its first "a:" element
    bool has_a;
    size_t line;
  };

  static int64_t dimension(std::string_view t) {
    int64_t n = 0;
    for (size_t i = 1; i < t.size() && std::isdigit(static_cast<unsigned char>(t[i])); ++i) {
      n = n > (int64_t{1} << 50) ? n : n * 10 + (t[i] - '0');
    }
    return n;
  }

  void report() {
    FbxRecord r;
    r.key = element_.key;
    r.parent = scopes_.empty() ? std::string_view() : std::string_view(scopes_.back().key);
    r.depth = static_cast<int64_t>(scopes_.size()) + 1;
    r.values = element_.values;
    r.first_array = element_.declared;
    r.value_steps = element_.steps;
    graph_->add(r);
  }

  // An element without a scope ends: an "a:" fills its scope's count; a "*N" needs a scope.
  bool finish() {
    if (!element_.active) return true;
    report();
    if (element_.key == "a" && !scopes_.empty() && !scopes_.back().has_a) {
      scopes_.back().held = element_.tokens;
      scopes_.back().has_a = true;
    }
    const Element e = element_;
    element_ = {};
    if (e.declared > 0) return refuse_array(e.key, e.declared, 0, 0);
    return true;
  }

  bool refuse_array(const std::string& key, int64_t declared, int64_t held, size_t line) {
    status_ = ParseError(path_ + (line ? ":" + std::to_string(line) : std::string()) + ": the FBX array \"" + key +
                         "\" declares " + std::to_string(declared) + " values but holds " + std::to_string(held));
    return false;
  }

  const std::string& path_;
  const Limits& lim_;
  FbxGraph* graph_;
  FbxCensus* census_;
  Element element_;
  std::vector<Scope> scopes_;
  Status status_ = Status::Ok();
};

bool space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

}  // namespace

Status walk_ascii_fbx(std::string_view bytes, const std::string& path, const Limits& lim, FbxGraph* graph,
                      FbxCensus* census) {
  AsciiWalk walk(path, lim, graph, census);
  const size_t n = bytes.find('\0') == std::string_view::npos ? bytes.size() : bytes.find('\0');
  size_t line = 1, begin = std::string_view::npos;
  bool comment = false;
  auto flush = [&](size_t end, Token type) {
    if (begin == std::string_view::npos) return true;
    const std::string_view t = bytes.substr(begin, end - begin);
    begin = std::string_view::npos;
    return walk.take(type, t, line);
  };
  for (size_t i = 0; i < n; ++i) {
    const char c = bytes[i];
    if (c == '\n') comment = false, ++line;
    if (comment) continue;
    bool ok = true;
    switch (c) {
      case '"': {
        if (begin != std::string_view::npos) return walk.status();  // Assimp: "unexpected double-quote"
        const size_t close = bytes.find('"', i + 1);
        if (close == std::string_view::npos || close >= n) return walk.status();
        for (size_t k = i; k < close; ++k) line += bytes[k] == '\n';
        begin = i;
        ok = flush(close + 1, Token::kData);
        i = close;
        break;
      }
      case ';':
        ok = flush(i, Token::kData);
        comment = true;
        break;
      case '{':
        ok = flush(i, Token::kData) && walk.take(Token::kOpen, {}, line);
        break;
      case '}':
        ok = flush(i, Token::kData) && walk.take(Token::kClose, {}, line);
        break;
      case ',':
        ok = flush(i, Token::kData) && walk.take(Token::kComma, {}, line);
        break;
      case ':':
        if (begin == std::string_view::npos) return walk.status();  // Assimp: "unexpected colon"
        ok = flush(i, Token::kKey);
        break;
      default:
        if (space(c)) {
          ok = flush(i, Token::kData);
        } else if (begin == std::string_view::npos) {
          begin = i;
        }
    }
    if (!ok) return walk.status();
  }
  if (flush(n, Token::kData)) walk.end();
  return walk.status();
}

}  // namespace meo::fbx
