// A speed said of a limb's path (docs/NATURAL_LANGUAGE.md, "The notes reader"): when the only change
// a clause asks is a speed and the direction beside the limb is where the movement already goes
// (back, home, out), the direction names the movement whose speed changes, not a new place.
#include "notes_path.hpp"

#include "rule_words.hpp"

namespace meo::llm::detail {
namespace {

using Words = std::vector<std::string>;

bool speed_word(const std::string& x) { return is_one_of(x, {"faster", "quicker", "quickly", "slower", "slowly"}); }

// Words that ask a change of place or of how far, which a speed beside them does not replace.
bool place_change(const std::string& x) {
  return is_one_of(x, {"higher", "lower", "further", "farther", "wider", "closer", "narrower", "straighter",
                       "straighten", "bend", "bent", "more", "less", "above", "below", "over", "under", "across"});
}

// The way back ("back", "home") or the way out ("out") said right after a limb; "" when none.
std::string path_after(const Words& w, size_t part, size_t speed) {
  for (size_t i = part + 1; i < speed; ++i) {
    if (is_one_of(w[i], {"back", "home"})) return "back";
    if (w[i] == "out") return "out";
  }
  return "";
}

bool time_word(const std::string& x) {
  return is_one_of(x, {"on", "after", "before", "when", "while", "as", "at", "during", "until"});
}

const char* action_noun(Action a) {
  switch (a) {
    case Action::kKick:
      return "kick";
    case Action::kPunch:
      return "punch";
    default:
      return nullptr;
  }
}

// The clause [a, b) read as its speed, appended to out; false when it is not of that shape.
bool read_clause(const Words& w, size_t a, size_t b, Action action, Words* out, std::vector<std::string>* said) {
  size_t speed = b, part = b;
  for (size_t i = a; i < b; ++i) {
    if (place_change(w[i])) return false;
    if (speed == b && speed_word(w[i])) speed = i;
  }
  if (speed == b) return false;
  for (size_t i = a; i < speed && part == b; ++i) {
    const auto parts = find_parts({w[i]});
    if (!parts.empty() && parts[0].part != Part::kGround && parts[0].part != Part::kWaist &&
        parts[0].part != Part::kHead && parts[0].part != Part::kChest)
      part = i;
  }
  if (part == b) return false;
  const std::string path = path_after(w, part, speed);
  if (path.empty()) return false;
  // The order's verb and determiner before the limb ("snap that foot", "bring the fist").
  size_t verb = part;
  while (verb > a && is_one_of(w[verb - 1], {"the", "that", "his", "her", "your", "their", "this", "left", "right"}))
    --verb;
  if (verb > a) --verb;
  bool own_time = false;
  for (size_t i = a; i < verb; ++i) own_time = own_time || time_word(w[i]);
  for (size_t i = speed + 1; i < b; ++i) own_time = own_time || time_word(w[i]);
  Words read(w.begin() + static_cast<long>(a), w.begin() + static_cast<long>(verb));
  const char* noun = action_noun(action);
  if (path == "out" && noun != nullptr) read.push_back(noun);
  read.push_back(w[speed]);
  if (path == "back" && noun != nullptr && !own_time) {
    read.push_back("after");
    read.push_back("the");
    read.push_back(noun);
  }
  read.insert(read.end(), w.begin() + static_cast<long>(speed + 1), w.begin() + static_cast<long>(b));
  if (said) {
    std::string from, to;
    for (size_t i = a; i < b; ++i) from += (from.empty() ? "" : " ") + w[i];
    for (const auto& x : read) to += (to.empty() ? "" : " ") + x;
    said->push_back("read \"" + from + "\" as \"" + to + "\" (a speed said of the way " + path + " is the speed)");
  }
  out->insert(out->end(), read.begin(), read.end());
  return true;
}

}  // namespace

Words read_path_speed(const Words& words, const Words& context, std::vector<std::string>* said) {
  const Action action = first_action(context);
  Words out;
  size_t a = 0;
  while (a <= words.size()) {
    size_t b = a;
    while (b < words.size() && !is_one_of(words[b], {",", "and", "then", "but"})) ++b;
    if (!read_clause(words, a, b, action, &out, said))
      out.insert(out.end(), words.begin() + static_cast<long>(a), words.begin() + static_cast<long>(b));
    if (b < words.size()) out.push_back(words[b]);
    a = b + 1;
  }
  return out;
}

}  // namespace meo::llm::detail
