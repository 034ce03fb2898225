// Translation time per note for the rule translator with its language libraries
// (docs/NATURAL_LANGUAGE.md, "The language libraries"; docs/BENCHMARKS.md, "Notes reader"). The
// notes are the instructions of the older train tables (paraphrases.tsv, paraphrases_fresh_train.tsv)
// and the notes table's train half, each translated on its clip after its history. The first
// translation in the process (which opens hunspell, Snowball and WordNet) is reported apart; the
// rest give the median, p95 and maximum. A benchmark, not a test: it prints and never fails on time.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "clips.hpp"
#include "meo/core/session/session.hpp"
#include "meo/llm/rule_translator.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Note {
  std::string id, clip, context, history, instruction;
};

std::vector<std::string> fields(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(line);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  return out;
}

uint32_t fnv1a32(const std::string& s) {
  uint32_t h = 2166136261u;
  for (unsigned char c : s) {
    h ^= c;
    h *= 16777619u;
  }
  return h;
}

// The rows of a paraphrase table; `train_half` keeps only the notes table's train rows (even hash).
std::vector<Note> read_notes(const std::string& file, bool train_half) {
  std::vector<Note> out;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto f = fields(line, '\t');
    if (f.size() != 7 || (train_half && fnv1a32(f[0]) % 2 != 0)) continue;
    out.push_back({f[0], f[2], f[3], f[4], f[5]});
  }
  return out;
}

const meo::test::Clip& clip_for(const std::string& spec) {
  static std::map<std::string, std::unique_ptr<meo::test::Clip>> cache;
  auto& slot = cache[spec];
  if (!slot) {
    const size_t at = spec.find('@');
    double a = 0, b = 0;
    if (at != std::string::npos) {
      const auto r = fields(spec.substr(at + 1), '-');
      a = std::atof(r[0].c_str());
      b = r.size() > 1 ? std::atof(r[1].c_str()) : 0;
    }
    slot = std::make_unique<meo::test::Clip>(meo::test::load_clip(spec, spec.substr(0, at), a, b));
  }
  return *slot;
}

// Milliseconds to translate `n` on its clip after its history (the history is not timed).
double time_note(const Note& n) {
  const auto& c = clip_for(n.clip);
  auto s = meo::Session::from_canonical(c.canonical, c.body_height);
  if (!s.ok()) return -1;
  s->set_playhead(s->motion(0).frame_count() / 3);
  meo::llm::RuleTranslator rules;
  std::istringstream hist(n.history);
  for (std::string h; std::getline(hist, h, '|');) {
    if (h.find_first_not_of(' ') == std::string::npos) continue;
    (void)s->edit(h, rules, n.context);
  }
  meo::TranslationRequest req{n.instruction, n.context, &*s};
  const auto t0 = Clock::now();
  auto t = rules.translate(req);
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return t.ok() ? ms : -1;
}

}  // namespace

int main() {
  const std::string dir = MEO_PARAPHRASE_DIR;
  std::vector<Note> notes = read_notes(dir + "/paraphrases.tsv", false);
  for (const auto& n : read_notes(dir + "/paraphrases_fresh_train.tsv", false)) notes.push_back(n);
  for (const auto& n : read_notes(dir + "/paraphrases_notes.tsv", true)) notes.push_back(n);
  if (notes.empty()) {
    std::fprintf(stderr, "no notes read from %s\n", dir.c_str());
    return 1;
  }
  // The first translation opens the libraries: a note that needs all three (a misspelling for
  // hunspell, an inflection for Snowball, an unseen verb for WordNet).
  Note warm = notes[0];
  warm.instruction = "stiffen the sholder while hunching";
  const double first = time_note(warm);
  std::vector<double> ms;
  double slowest = 0;
  std::string slowest_note;
  for (size_t i = 0; i < notes.size(); ++i) {
    const double t = time_note(notes[i]);
    if (t >= 0) ms.push_back(t);
    if (t > slowest) {
      slowest = t;
      slowest_note = notes[i].instruction;
    }
  }
  std::sort(ms.begin(), ms.end());
  const auto q = [&](double p) { return ms[std::min(ms.size() - 1, static_cast<size_t>(p * (ms.size() - 1) + 0.5))]; };
  std::printf("notes reader: %zu notes translated (older train tables + the notes table's train half)\n", ms.size());
  std::printf("first translation in the process (opens hunspell, Snowball, WordNet): %.1f ms\n", first);
  std::printf("per note after that: median %.2f ms, p95 %.2f ms, max %.2f ms (\"%s\")\n", q(0.5), q(0.95), ms.back(),
              slowest_note.c_str());
  return 0;
}
