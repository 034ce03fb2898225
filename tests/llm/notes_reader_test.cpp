// The notes reader's language libraries and its handling of bad input (docs/NATURAL_LANGUAGE.md,
// "The language libraries"): the MEO concepts table reached through WordNet, hunspell's corrections
// with meo's vocabulary, Snowball's stems, and a clear sentence, with the session unchanged, for
// notes that are too long, in another language, emoji, control characters or only punctuation.
#include <gtest/gtest.h>

#include <string>

#include "clips.hpp"
#include "meo/core/session/session.hpp"
#include "meo/llm/prompt.hpp"
#include "meo/llm/rule_translator.hpp"
#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "notes_tokens.hpp"
#include "rule_words.hpp"

namespace meo {
namespace {

using llm::nlp::meaning_of;

// Every concept's reading is a word (or words) the grammar reads, and every seed is a WordNet lemma
// of the concept's part of speech: a misspelt seed would never be reached.
TEST(NotesReader, ConceptsTableIsSound) {
  ASSERT_TRUE(llm::nlp::wordnet_ready()) << "WordNet 3.0 (package wordnet-base) is needed for this test";
  for (const auto& c : llm::nlp::concepts()) {
    std::string seeds = c.seeds;
    size_t a = 0;
    while (a < seeds.size()) {
      size_t b = seeds.find(' ', a);
      if (b == std::string::npos) b = seeds.size();
      const std::string seed = seeds.substr(a, b - a);
      EXPECT_FALSE(llm::nlp::synsets(seed, c.pos, 1).empty()) << seed << " is no WordNet lemma (" << c.reads << ")";
      a = b + 1;
    }
  }
}

TEST(NotesReader, WordNetMapsUnseenWordsOntoConcepts) {
  ASSERT_TRUE(llm::nlp::wordnet_ready());
  EXPECT_EQ(meaning_of("stiffen").reads, "straighten");
  EXPECT_EQ(meaning_of("sword").reads, "hand");
  EXPECT_EQ(meaning_of("swifter").reads, "faster");
  EXPECT_EQ(meaning_of("deeper").reads, "lower");
  EXPECT_EQ(meaning_of("jaw").reads, "head");
  EXPECT_EQ(meaning_of("thigh").reads, "leg");
  EXPECT_EQ(meaning_of("hoist").reads, "raise");
  // Words with no road to a concept stay unmapped.
  EXPECT_EQ(meaning_of("spaghetti").reads, "");
  EXPECT_EQ(meaning_of("democracy").reads, "");
}

TEST(NotesReader, TokensStageSaysWhatItRead) {
  std::vector<std::string> notes;
  const auto w = llm::detail::read_tokens(llm::detail::tokenize("stiffen the arms"), &notes);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0], "straighten");
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("WordNet"), std::string::npos) << notes[0];
  notes.clear();
  if (llm::nlp::speller_ready(llm::detail::grammar_words())) {
    const auto v = llm::detail::read_tokens(llm::detail::tokenize("sholdr hihger"), &notes);
    EXPECT_EQ(v[0], "shoulder");
    EXPECT_EQ(v[1], "higher");
  }
  // Words the grammar reads, and time words, never change.
  const auto k = llm::detail::read_tokens(llm::detail::tokenize("kick higher at the top"), nullptr);
  EXPECT_EQ(k, llm::detail::tokenize("kick higher at the top"));
}

// Bad input: one clear sentence back, no edit, the session as it was.
TEST(NotesReader, BadInputGetsASentenceAndLeavesTheSession) {
  const test::Clip& c = test::load_clip("kick", "cmu-daz/martial/03.bvh", 13.5, 16.5);
  auto s = Session::from_canonical(c.canonical, c.body_height);
  ASSERT_TRUE(s.ok()) << s.status().message();
  llm::RuleTranslator rules;
  std::string long_note;
  while (long_note.size() < 10240) long_note += "the arm goes somewhere around over there and ";
  // Each bad note and a word its sentence must hold.
  const std::pair<std::string, const char*> notes[] = {
      {long_note, "characters long"},
      {"\xd0\xbf\xd0\xbe\xd0\xb4\xd0\xbd\xd0\xb8\xd0\xbc\xd0\xb8 \xd1\x80\xd1\x83\xd0\xba\xd1\x83", "English"},
      {"\xf0\x9f\x98\x80\xf0\x9f\x94\xa5\xf0\x9f\x92\xaf", "English"},
      {std::string("\x01\x02\x07\x1b[31m\x7f", 9), "control characters"},
      {"?!?! ... ;;; --- !!!", "English"},
      {"haz la patada m\xc3\xa1s alta por favor",
       llm::nlp::speller_ready(llm::detail::grammar_words()) ? "English" : ""}};
  for (const auto& [n, word] : notes) {
    const int before = s->motion_count();
    TranslationRequest req{n, "a person kicks", &*s};
    auto t = rules.translate(req);
    ASSERT_TRUE(t.ok()) << t.status().message();
    EXPECT_EQ(t->kind, Translation::Kind::kNotUnderstood) << n.substr(0, 40);
    EXPECT_EQ(t->message.find('\x1b'), std::string::npos);  // nothing of the note's control bytes echoed
    EXPECT_FALSE(t->message.empty());
    EXPECT_LT(t->message.size(), 600u) << t->message.substr(0, 80);
    EXPECT_NE(t->message.find('.'), std::string::npos) << t->message;
    EXPECT_NE(t->message.find(word), std::string::npos) << t->message;
    auto e = s->edit(n, rules, "a person kicks");
    EXPECT_FALSE(e.ok());
    EXPECT_EQ(s->motion_count(), before);
  }
}

// The LLM prompt names the same phases the rule translator reads ("at the bottom" of a bow).
TEST(NotesReader, PromptNamesTheMotionsPhases) {
  const test::Clip& c = test::load_clip("bow", "bandai-eval/dataset-1_bow_normal_001.bvh", 0, 0);
  auto s = Session::from_canonical(c.canonical, c.body_height);
  ASSERT_TRUE(s.ok());
  const auto bow = llm::build_prompt(*s, "bow deeper", "a man bows");
  EXPECT_NE(bow.back().content.find("the bottom of the bow: when_joint(\"head\", \"lowest\")"), std::string::npos);
  const auto walk = llm::build_prompt(*s, "faster", "a person walks");
  EXPECT_EQ(walk.back().content.find("offline reader uses"), std::string::npos);
}

}  // namespace
}  // namespace meo
