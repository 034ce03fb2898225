// The notes reader's language libraries and its handling of bad input (docs/NATURAL_LANGUAGE.md,
// "The language libraries"): the MEO concepts table reached through WordNet, hunspell's corrections
// with meo's vocabulary, Snowball's stems, and a clear sentence, with the session unchanged, for
// notes that are too long, in another language, emoji, control characters or only punctuation.
#include <gtest/gtest.h>

#include <clocale>
#include <string>
#include <tuple>

#include "clips.hpp"
#include "meo/core/session/session.hpp"
#include "meo/llm/prompt.hpp"
#include "meo/llm/rule_translator.hpp"
#include "nlp/concepts.hpp"
#include "nlp/nlp.hpp"
#include "notes_describe.hpp"
#include "notes_fallback.hpp"
#include "notes_parse.hpp"
#include "notes_props.hpp"
#include "notes_relations.hpp"
#include "notes_tokens.hpp"
#include "notes_verbs.hpp"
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
  // A less frequent sense the context names: the blade of swordplay is a sword, held in the hand.
  EXPECT_EQ(llm::nlp::meaning_in_context("blade", {"a", "person", "does", "swordplay"}).reads, "hand");
  EXPECT_EQ(llm::nlp::meaning_in_context("blade", {"a", "person", "walks"}).reads, "");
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

// The props stage: a held ball is the hand, "closer to the ground" beside a part is lower, a lean
// with no direction goes forward, a missing movement is asked for; the grammar's own words stay.
TEST(NotesReader, PropsStageReadsHeldThingsAndMissingMovements) {
  using llm::detail::read_props;
  using llm::detail::tokenize;
  std::vector<std::string> said;
  EXPECT_EQ(read_props(tokenize("dribble the ball lower"), &said), tokenize("dribble the hand lower"));
  EXPECT_EQ(said.size(), 1u);
  EXPECT_EQ(read_props(tokenize("the ball hand lower"), nullptr), tokenize("the ball hand lower"));
  EXPECT_EQ(read_props(tokenize("bounce the ball higher"), nullptr), tokenize("bounce the ball higher"));
  EXPECT_EQ(read_props(tokenize("the hand closer to the ground"), nullptr), tokenize("the hand lower"));
  EXPECT_EQ(read_props(tokenize("pin it to the ground"), nullptr), tokenize("pin it to the ground"));
  EXPECT_EQ(read_props(tokenize("more lean"), nullptr), tokenize("more lean forward"));
  EXPECT_EQ(read_props(tokenize("lean back more"), nullptr), tokenize("lean back more"));
  EXPECT_EQ(read_props(tokenize("the dash has no lean"), nullptr), tokenize("lean forward more"));
  EXPECT_EQ(read_props(tokenize("the hand never gets above his head"), nullptr),
            tokenize("the hand higher when the hand is highest"));
  EXPECT_EQ(read_props(tokenize("stretch the legs"), nullptr), tokenize("straighten the legs"));
  EXPECT_EQ(read_props(tokenize("stretch up tall"), nullptr), tokenize("stand taller"));
  EXPECT_EQ(read_props(tokenize("stretch the arms out"), nullptr), tokenize("stretch the arms out"));
  EXPECT_EQ(read_props(tokenize("never lift the hand above the head"), nullptr),
            tokenize("never lift the hand above the head"));
}

// Times and sides from the motion: a time clause naming the context's own movement is its phase; in a
// gait a leg goes higher at its own top every step; "pause after each punch" is refused with a
// sentence, not an invalid program.
TEST(NotesReader, MotionTimesFromTheContextsOwnMovement) {
  llm::RuleTranslator rules;
  const auto program_of = [&](const test::Clip& c, const std::string& note, const std::string& ctx) {
    auto s = Session::from_canonical(c.canonical, c.body_height);
    EXPECT_TRUE(s.ok());
    TranslationRequest req{note, ctx, &*s};
    auto t = rules.translate(req);
    EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.status().message());
    return t.ok() ? *t : Translation{};
  };
  const test::Clip& scoop = test::load_clip("scoop", "cmu-cc/002_06.bvh", 0, 0);
  const auto s = program_of(scoop, "don't fold over so much when he scoops",
                            "a person bends over, scoops something up, rises and lifts an arm");
  ASSERT_EQ(s.kind, Translation::Kind::kProgram);
  ASSERT_EQ(s.program.ops.size(), 1u);
  EXPECT_EQ(s.program.ops[0].direction, "extend");
  EXPECT_EQ(s.program.ops[0].time.moment, "lowest");
  const test::Clip& jog = test::load_clip("jog", "cmu-cc/002_03.bvh", 0, 0);
  const auto j = program_of(jog, "lift the knees higher as he runs", "a person jogs");
  ASSERT_EQ(j.kind, Translation::Kind::kProgram);
  ASSERT_EQ(j.program.ops.size(), 2u);
  for (const auto& o : j.program.ops) {
    EXPECT_EQ(o.time.occurrence, "all");
    EXPECT_EQ(o.time.moment, "highest");
    EXPECT_EQ(o.time.joint.substr(0, 4), o.joint.substr(0, 4));  // each leg at its own top
  }
  const test::Clip& walk = test::load_clip("walk", "cmu-cc/007_07.bvh", 0, 0);
  const auto w = program_of(walk, "on each step lift the foot higher", "a person walks");
  ASSERT_EQ(w.kind, Translation::Kind::kProgram);
  EXPECT_EQ(w.program.ops.size(), 2u);
  const test::Clip& punch = test::load_clip("punches", "cmu-cc/002_05.bvh", 0, 0);
  // A pause after every punch: one pause an occurrence (docs/MEO_LANGUAGE.md, "Repeated moments").
  const auto p = program_of(punch, "pause after each punch", "a person punches and strikes");
  ASSERT_EQ(p.kind, Translation::Kind::kProgram) << p.message;
  ASSERT_EQ(p.program.ops.size(), 1u);
  EXPECT_EQ(p.program.ops[0].speed, "pause");
  EXPECT_EQ(p.program.ops[0].time.occurrence, "all");
}

// The ops the rule translator makes of `note` on a fresh session of `c`; none (and a failure) when
// it makes no program.
std::vector<program::Op> ops_of(const test::Clip& c, const std::string& note, const std::string& ctx) {
  llm::RuleTranslator rules;
  auto s = Session::from_canonical(c.canonical, c.body_height);
  EXPECT_TRUE(s.ok());
  TranslationRequest req{note, ctx, &*s};
  auto t = rules.translate(req);
  EXPECT_TRUE(t.ok() && t->kind == Translation::Kind::kProgram) << note;
  return t.ok() ? t->program.ops : std::vector<program::Op>{};
}

// Wordings read by general means, not by their phrasing (docs/NATURAL_LANGUAGE.md, "The notes
// reader"): an elliptic comparative after the spelling step, too little of a change ("barely", "not
// enough") as more of it, "too" before a WordNet adjective, a problem said with its degree, a lean
// too far, both shoulders as the spine, and a WordNet noun for a step.
// The parse stage (docs/NATURAL_LANGUAGE.md, "The language libraries", link-grammar): a linking
// verb the parse links to a predicate leaves the description; a verb with no predicate keeps it.
TEST(NotesReader, ParseStageReadsDescriptionsThroughTheirParse) {
  const std::string host_locale = std::setlocale(LC_ALL, nullptr);
  if (!llm::nlp::parser_ready())
    GTEST_SKIP() << "link-grammar (liblink-grammar5, link-grammar-dictionaries-en) missing";
  using llm::detail::read_parse;
  using llm::detail::tokenize;
  std::vector<std::string> said;
  EXPECT_EQ(read_parse(tokenize("he looks too stiff"), &said), tokenize("too stiff"));
  ASSERT_EQ(said.size(), 1u);
  EXPECT_NE(said[0].find("link-grammar"), std::string::npos) << said[0];
  EXPECT_EQ(read_parse(tokenize("he's hunched over too much"), nullptr), tokenize("hunched over too much"));
  // A progressive keeps its subject, the mark of a description.
  EXPECT_EQ(read_parse(tokenize("he is leaning back too far"), nullptr), tokenize("he leaning back too far"));
  // "looks down": no predicate, the head's verb stays.
  said.clear();
  EXPECT_EQ(read_parse(tokenize("he looks down too much"), &said), tokenize("he looks down too much"));
  EXPECT_TRUE(said.empty());
  // An order has no subject; it comes back as it was, clause by clause.
  EXPECT_EQ(read_parse(tokenize("kick higher, and keep the hands up"), nullptr),
            tokenize("kick higher, and keep the hands up"));
  // "also" starting a change of its own joins clauses; before a part it stays.
  EXPECT_EQ(read_parse(tokenize("arm higher, also slower"), nullptr), tokenize("arm higher, slower"));
  EXPECT_EQ(read_parse(tokenize("raise it, also the left hand"), nullptr), tokenize("raise it, also the left hand"));
  // A comparative after a bend is its degree; the trunk bends at the waist, not at a hip.
  EXPECT_EQ(read_parse(tokenize("bend deeper from the hips"), nullptr), tokenize("bend at the waist more"));
  EXPECT_EQ(read_parse(tokenize("bend further forward"), nullptr), tokenize("bend further forward"));
  // Long notes are not parsed.
  std::string long_note;
  for (int i = 0; i < 70; ++i) long_note += "very ";
  const auto many = tokenize(long_note + "he looks too stiff");
  EXPECT_EQ(read_parse(many, nullptr), many);
  EXPECT_EQ(std::setlocale(LC_ALL, nullptr), host_locale) << "opening link-grammar changed the process's locale";
}

// A parse is bounded: a clause over 12 words is not parsed at all; the host's locale is kept.
TEST(NotesReader, ParserTakesShortSentencesOnly) {
  if (!llm::nlp::parser_ready()) GTEST_SKIP() << "link-grammar missing";
  const std::string locale = std::setlocale(LC_ALL, nullptr);
  EXPECT_TRUE(llm::nlp::parse_sentence("he looks too stiff").has_value());
  EXPECT_EQ(std::setlocale(LC_ALL, nullptr), locale) << "the parser changed the process's locale";
  EXPECT_FALSE(llm::nlp::parse_sentence("one two three four five six seven eight nine ten eleven twelve thirteen"));
}

TEST(NotesReader, WordingsReadByGeneralMeans) {
  const test::Clip kick = test::load_clip("kick", "cmu-daz/martial/03.bvh", 13.5, 16.5);
  const auto both = ops_of(kick, "make the kick fastr and highr", "a martial artist kicks");
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].kind, program::OpKind::kChangeSpeed);
  EXPECT_EQ(both[1].kind, program::OpKind::kTranslate);
  EXPECT_EQ(both[1].direction, "up");
  const auto scant = ops_of(kick, "the knee barely bends", "a martial artist kicks");  // too little: more of it
  ASSERT_EQ(scant.size(), 1u);
  EXPECT_EQ(scant[0].direction, "flex");
  const test::Clip walk = test::load_clip("walk", "cmu-cc/007_11.bvh", 0, 0);
  const test::Clip bow = test::load_clip("bow", "bandai-eval/dataset-1_bow_normal_001.bvh", 0, 0);
  const auto raised = ops_of(walk, "the hands are too raised", "a person walks");
  ASSERT_EQ(raised.size(), 2u);
  EXPECT_EQ(raised[0].direction, "down");
  // A problem said with its degree: the fix answers the degree once ("drops too much" -> up).
  const auto drops = ops_of(bow, "the head drops too much", "a man bows");
  ASSERT_EQ(drops.size(), 1u);
  EXPECT_EQ(drops[0].direction, "extend");
  const auto lean = ops_of(walk, "he leans too far forward", "a person walks");
  ASSERT_EQ(lean.size(), 1u);
  EXPECT_EQ(lean[0].direction, "extend");
  const auto shoulders = ops_of(walk, "head up, shoulders back", "a person walks");
  ASSERT_EQ(shoulders.size(), 2u);
  EXPECT_EQ(shoulders[1].joint, "waist");
  EXPECT_EQ(shoulders[1].direction, "extend");
  const auto strides = ops_of(walk, "longer strides", "a person walks");
  ASSERT_EQ(strides.size(), 1u);
  EXPECT_EQ(strides[0].direction, "forward");
}

// The parse stage's neighbours, each a general reading: WordNet's change concept for a verb the
// grammar does not read with a part, the speed as a noun, a part "too" after an edit, a bend with
// no part in a gait, and "also" starting a change of its own.
TEST(NotesReader, LexiconReadingsOfTheNotesReader) {
  const test::Clip jump = test::load_clip("jump", "cmu-cc/001_01.bvh", 2.4, 5.0);
  const auto tuck = ops_of(jump, "tuck the legs in the air", "a person does a forward jump");
  ASSERT_EQ(tuck.size(), 2u);
  EXPECT_EQ(tuck[0].joint, "left_knee");
  EXPECT_EQ(tuck[0].direction, "flex");
  EXPECT_EQ(tuck[0].time.moment, "highest");
  const test::Clip walk = test::load_clip("walk", "cmu-cc/007_11.bvh", 0, 0);
  const auto speed = ops_of(walk, "less speed at the end", "a person walks");
  ASSERT_EQ(speed.size(), 1u);
  EXPECT_EQ(speed[0].speed, "slow");
  EXPECT_EQ(speed[0].time.moment, "middle_of_motion");  // "at the end": the second half
  const auto stiff = ops_of(walk, "he looks too stiff", "a person walks");
  ASSERT_EQ(stiff.size(), 2u);
  EXPECT_EQ(stiff[0].joint, "left_knee");
  EXPECT_EQ(stiff[0].direction, "flex");
  // "on the punches" is the time of the change (the punch), not every punch.
  const test::Clip punches = test::load_clip("punches", "bandai-eval/dataset-1_punch_normal_002.bvh", 0, 0);
  const auto reach = ops_of(punches, "a little less arm on the punches", "a boxer throws punches");
  ASSERT_EQ(reach.size(), 1u);
  EXPECT_EQ(reach[0].direction, "backward");
  EXPECT_EQ(reach[0].time.moment, "furthest_from_body");
  EXPECT_EQ(reach[0].time.occurrence, "");
  const test::Clip raise = test::load_clip("raise", "bandai-eval/dataset-2_raise-up-right-hand_normal_001.bvh", 0, 0);
  const auto two = ops_of(raise, "arm higher, also slower", "a person raises the right hand");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NE(two[0].joint.find("right"), std::string::npos) << two[0].joint;  // "also" is no other side
  EXPECT_EQ(two[1].kind, program::OpKind::kChangeSpeed);
  {
    llm::RuleTranslator rules;
    auto s = Session::from_canonical(walk.canonical, walk.body_height);
    ASSERT_TRUE(s.ok());
    ASSERT_TRUE(s->edit("bend the knees", rules, "a person walks").ok());
    auto t = rules.translate(TranslationRequest{"now the elbows too", "a person walks", &*s});
    ASSERT_TRUE(t.ok() && t->kind == Translation::Kind::kProgram) << (t.ok() ? t->message : t.status().message());
    ASSERT_EQ(t->program.ops.size(), 2u);
    EXPECT_EQ(t->program.ops[0].joint, "left_elbow");
    EXPECT_EQ(t->program.ops[0].direction, "flex");
    EXPECT_EQ(t->program.load, "motion_1");  // on top of the knees, not in their place
  }
  // A movement the MEOs cannot express is still refused by name, not read through WordNet.
  llm::RuleTranslator rules;
  auto s = Session::from_canonical(walk.canonical, walk.body_height);
  ASSERT_TRUE(s.ok());
  auto twist = rules.translate(TranslationRequest{"twist the torso to the left", "", &*s});
  ASSERT_TRUE(twist.ok());
  EXPECT_EQ(twist->kind, Translation::Kind::kNotUnderstood);
}

// What a review found read backwards, each fixed by a general rule: a verb concept's opposite is
// the grammar's comparative ("too hurried" is slower), a negated state held longer is no pause, an
// elliptic comparative keeps its own degree, and "barely" in an order is no complaint.
TEST(NotesReader, ReviewedReadings) {
  const test::Clip bow = test::load_clip("bow", "bandai-eval/dataset-1_bow_normal_001.bvh", 0, 0);
  const auto hurried = ops_of(bow, "the bow is too hurried", "a man bows");
  ASSERT_EQ(hurried.size(), 1u);
  EXPECT_EQ(hurried[0].kind, program::OpKind::kChangeSpeed);
  EXPECT_EQ(hurried[0].speed, "slow");
  {
    llm::RuleTranslator rules;  // "don't stay down longer": whatever it reads, no pause
    auto s = Session::from_canonical(bow.canonical, bow.body_height);
    ASSERT_TRUE(s.ok());
    auto t = rules.translate(TranslationRequest{"don't stay down longer", "a man bows", &*s});
    ASSERT_TRUE(t.ok());
    if (t->kind == Translation::Kind::kProgram) {
      for (const auto& op : t->program.ops) {
        EXPECT_NE(op.speed, "pause") << "don't stay down longer";
      }
    }
  }
  const test::Clip kick = test::load_clip("kick", "cmu-daz/martial/03.bvh", 13.5, 16.5);
  const auto alone = ops_of(kick, "make the kick much higher", "a martial artist kicks");
  const auto both = ops_of(kick, "make the kick faster and much higher", "a martial artist kicks");
  ASSERT_EQ(alone.size(), 1u);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[1].amount, alone[0].amount);
  EXPECT_NE(both[1].amount, "normal");
  const auto barely = ops_of(kick, "barely bend the knee", "a martial artist kicks");
  ASSERT_EQ(barely.size(), 1u);
  EXPECT_NE(barely[0].amount, "a_lot");
}

// The verbs and relations stages (docs/NATURAL_LANGUAGE.md, "The notes reader"): a limb said by what
// it does, a movement named after "instead of", a simile left out, a gaze said of the person, a hand
// that points; a limb placed at a body part with any preposition, "both" before a placed part, "it"
// after an action, "the right one" after a relation, a thing held in a named hand, "that" part.
TEST(NotesReader, VerbsAndRelationsStagesReadWordsAsTheGrammarsOwn) {
  ASSERT_TRUE(llm::nlp::wordnet_ready()) << "WordNet 3.0 (package wordnet-base) is needed for this test";
  using llm::detail::read_relations;
  using llm::detail::read_verbs;
  using llm::detail::tokenize;
  std::vector<std::string> said;
  EXPECT_EQ(read_verbs(tokenize("the arm that's not waving, rest it on her hip"), &said),
            tokenize("the other arm, rest it on her hip"));
  EXPECT_EQ(said.size(), 1u);
  EXPECT_EQ(read_verbs(tokenize("the leg that kicks higher"), nullptr), tokenize("the kicking leg higher"));
  EXPECT_EQ(read_verbs(tokenize("the non kicking knee"), nullptr), tokenize("the other knee"));
  EXPECT_EQ(read_verbs(tokenize("the leg he stands on"), nullptr), tokenize("the standing leg"));
  EXPECT_EQ(read_verbs(tokenize("the hand he is not waving with"), nullptr), tokenize("the other hand"));
  EXPECT_EQ(read_verbs(tokenize("the arm that is bent"), nullptr), tokenize("the arm that is bent"));  // a state
  EXPECT_EQ(read_verbs(tokenize("squat instead of bending over"), nullptr), tokenize("squat"));
  // A part after "instead of" is replaced too, when another part was said before it.
  EXPECT_EQ(read_verbs(tokenize("bend the knees instead of only the back"), nullptr), tokenize("bend the knees"));
  EXPECT_EQ(read_verbs(tokenize("instead of the knees"), nullptr), tokenize("instead of the knees"));
  EXPECT_EQ(read_verbs(tokenize("duck, like a punch goes over his head"), nullptr), tokenize("duck"));
  // Not when the rest says no part and no action: the simile may be all the note says of it.
  EXPECT_EQ(read_verbs(tokenize("deeper, like he is sorry"), nullptr), tokenize("deeper, like he is sorry"));
  EXPECT_EQ(read_verbs(tokenize("raise the arm, like he knows it"), nullptr), tokenize("raise the arm"));
  EXPECT_EQ(read_verbs(tokenize("more height, like a lot more"), nullptr), tokenize("more height, like a lot more"));
  EXPECT_EQ(read_verbs(tokenize("he looks up"), nullptr), tokenize("look up"));
  EXPECT_EQ(read_verbs(tokenize("gazing up at the sky"), nullptr), tokenize("look up at the sky"));  // WordNet
  EXPECT_EQ(read_verbs(tokenize("he stares at the ceiling"), nullptr), tokenize("look at the ceiling"));
  EXPECT_EQ(read_verbs(tokenize("don't stare at the floor"), nullptr), tokenize("don't stare at the floor"));
  EXPECT_EQ(read_verbs(tokenize("lean the head forward"), nullptr), tokenize("tilt the head down"));
  EXPECT_EQ(read_verbs(tokenize("tip the chin back"), nullptr), tokenize("tilt the head back"));
  EXPECT_EQ(read_verbs(tokenize("move the head back"), nullptr), tokenize("move the head back"));  // no lean
  EXPECT_EQ(read_verbs(tokenize("point up"), nullptr), tokenize("move the hand up"));
  EXPECT_EQ(read_verbs(tokenize("at the lowest point, look down"), nullptr),
            tokenize("at the lowest point, look down"));
  EXPECT_EQ(read_verbs(tokenize("point the toes"), nullptr), tokenize("point the toe"));
  EXPECT_EQ(read_relations(tokenize("right hand at the ear"), nullptr), tokenize("right hand to the ear"));
  EXPECT_EQ(read_relations(tokenize("cup both hands round his mouth"), nullptr), tokenize("cup hands to his mouth"));
  EXPECT_EQ(read_relations(tokenize("bend the leg at the knee"), nullptr), tokenize("bend the leg at the knee"));
  EXPECT_EQ(read_relations(tokenize("look at his hands"), nullptr), tokenize("look at his hands"));
  EXPECT_EQ(read_relations(tokenize("kick at knee height"), nullptr), tokenize("kick at knee height"));
  EXPECT_EQ(read_relations(tokenize("keep both feet on the ground"), nullptr),
            tokenize("keep both feet on the ground"));
  EXPECT_EQ(read_relations(tokenize("wave it above the head"), nullptr), tokenize("wave the hand above the head"));
  // A region of a part, and "the back" (with its determiner) as the body's back.
  EXPECT_EQ(read_relations(tokenize("the left hand at the side of the head"), nullptr),
            tokenize("the left hand next to the head"));
  EXPECT_EQ(read_relations(tokenize("the right hand to the back of the head"), nullptr),
            tokenize("the right hand behind the head"));
  EXPECT_EQ(read_relations(tokenize("hands clasped at the back"), nullptr), tokenize("hands clasped behind the waist"));
  EXPECT_EQ(read_relations(tokenize("bring the hands back"), nullptr), tokenize("bring the hands back"));
  EXPECT_EQ(read_relations(tokenize("the left hand over the right one"), nullptr),
            tokenize("the left hand over the right hand"));
  EXPECT_EQ(read_relations(tokenize("a hand in his left hand, drop that shoulder"), nullptr),
            tokenize("his left hand, drop the left shoulder"));
  EXPECT_EQ(read_relations(tokenize("he has a hot coffee in his right hand"), nullptr),
            tokenize("he has his right hand"));
  {  // WordNet: a hip_pocket is a kind of pocket
    EXPECT_EQ(read_relations(tokenize("the hand goes in the pocket"), nullptr), tokenize("the hand goes to the hip"));
    EXPECT_EQ(read_relations(tokenize("hands in the pockets"), nullptr), tokenize("hands to the hip"));
    // A made thing (WordNet: an artifact) placed at a body part is in the hand; not when a hand is said.
    EXPECT_EQ(read_relations(tokenize("bring the phone to the ear"), nullptr), tokenize("bring the hand to the ear"));
    EXPECT_EQ(read_relations(tokenize("hold the umbrella over the head"), nullptr),
              tokenize("hold the hand over the head"));
    EXPECT_EQ(read_relations(tokenize("bring the phone to the ear with the left hand"), nullptr),
              tokenize("bring the phone to the ear with the left hand"));
    // A thing held ("a cup", read as "a hand") is in the one hand the note names with a side.
    EXPECT_EQ(read_relations(tokenize("she carries a hand of tea, the right hand in front of the chest"), nullptr),
              tokenize("she carries a right hand of tea, the right hand in front of the chest"));
    EXPECT_EQ(read_relations(tokenize("a hand of tea, the right hand up, the left hand down"), nullptr),
              tokenize("a hand of tea, the right hand up, the left hand down"));
    // A place cannot be held at every occurrence; the direction said can.
    EXPECT_EQ(read_relations(tokenize("bring the fists back to the chest after each strike"), nullptr),
              tokenize("bring the fists back after each strike"));
    EXPECT_EQ(read_relations(tokenize("bring the fists back to the chest after the strike"), nullptr),
              tokenize("bring the fists back to the chest after the strike"));
    // A verb that is a kind of touching in WordNet, with the part and the hand: "touch".
    EXPECT_EQ(read_relations(tokenize("hug the chest with both arms"), nullptr),
              tokenize("touch the chest with both arms"));
    EXPECT_EQ(read_relations(tokenize("lift the chest with both arms"), nullptr),
              tokenize("lift the chest with both arms"));  // a verb the grammar reads
    EXPECT_EQ(read_relations(tokenize("hide the face with the hands"), nullptr),
              tokenize("touch the face with the hands"));  // done to a part with the hands
    // A body word WordNet makes a body part, at a place: its part; "the top" is no body part.
    EXPECT_EQ(read_relations(tokenize("a finger to the lips"), nullptr), tokenize("a finger to the head"));
    EXPECT_EQ(read_relations(tokenize("hands up at the top"), nullptr), tokenize("hands up at the top"));
  }
}

// The same families end to end, each phrasing written before the readings: the reading's program.
TEST(NotesReader, VerbsAndRelationsEndToEnd) {
  ASSERT_TRUE(llm::nlp::wordnet_ready()) << "WordNet 3.0 (package wordnet-base) is needed for this test";
  const test::Clip call = test::load_clip("call", "bandai-eval/dataset-1_call_normal_001.bvh", 0, 0);
  for (const char* note :
       {"right hand at the ear", "put both hands around the mouth", "hold the right hand by the ear"}) {
    const auto ops = ops_of(call, note, "a person calls out to someone");
    ASSERT_FALSE(ops.empty()) << note;
    EXPECT_EQ(ops[0].kind, program::OpKind::kRelativeTranslate) << note;
    EXPECT_EQ(ops[0].target, "head") << note;
  }
  const test::Clip kick = test::load_clip("kick_r", "bandai-eval/dataset-1_kick_normal_001.bvh", 1.0, 3.5);
  const auto toes = ops_of(kick, "point the toes at the top of the kick", "a person kicks with the right leg");
  ASSERT_EQ(toes.size(), 1u);
  EXPECT_EQ(toes[0].joint, "right_foot");
  EXPECT_EQ(toes[0].direction, "extend");
  EXPECT_EQ(toes[0].time.moment, "highest");
  const auto standing = ops_of(kick, "the leg that is not kicking, bend it", "a person kicks with the right leg");
  ASSERT_EQ(standing.size(), 1u);
  EXPECT_EQ(standing[0].joint, "left_knee");
  const test::Clip wave = test::load_clip("wave_l", "bandai-eval/dataset-2_wave-left-hand_elderly_001.bvh", 0, 0);
  for (const char* note :
       {"the arm that's not waving, rest it on her hip", "the hand that isn't waving goes on the hip"}) {
    const auto ops = ops_of(wave, note, "an elderly woman waves");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "right_hand") << note;
    EXPECT_EQ(ops[0].target, "right_hip") << note;
  }
  const auto above = ops_of(wave, "wave it above the head", "an elderly woman waves");
  ASSERT_EQ(above.size(), 1u);
  EXPECT_EQ(above[0].direction, "above");
  EXPECT_EQ(above[0].target, "head");
  const test::Clip scoop = test::load_clip("scoop", "cmu-cc/002_06.bvh", 0, 6);
  for (const char* note : {"squat instead of bending over", "crouch down rather than bending over"}) {
    const auto ops = ops_of(scoop, note, "a man bends over and scoops something up");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "waist") << note;
    EXPECT_EQ(ops[0].direction, "down") << note;
  }
  const test::Clip guide = test::load_clip("guide", "bandai-eval/dataset-1_guide_normal_001.bvh", 0, 0);
  const auto point = ops_of(guide, "point higher", "a person shows the way with the right hand");
  ASSERT_EQ(point.size(), 1u);
  EXPECT_EQ(point[0].joint, "right_hand");
  EXPECT_EQ(point[0].direction, "up");
  const test::Clip walk = test::load_clip("walk", "cmu-cc/007_11.bvh", 0, 0);
  for (const char* note : {"he looks up at the end", "at the end he looks to the ceiling", "look to the sky"}) {
    const auto ops = ops_of(walk, note, "a man walks");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "head") << note;
    EXPECT_EQ(ops[0].direction, "extend") << note;
  }
  const test::Clip fight = test::load_clip("fight", "cmu-daz/martial/05.bvh", 0, 0);
  const auto duck =
      ops_of(fight, "duck at the start, like a punch goes over his head", "a fighter throws kicks and punches");
  ASSERT_EQ(duck.size(), 1u);
  EXPECT_EQ(duck[0].joint, "waist");
  EXPECT_EQ(duck[0].direction, "down");
}

// Times and sides from the motion and the history (docs/NATURAL_LANGUAGE.md, "Phases of the
// motion"): a standing limb leaves the action's times on the acting limb, a time around the context's
// movement, a hold at the moment of the change before it, a gesture's furthest reach as its phase,
// the unsided hand of a punch as the punching hand, a state held longer as a pause, and a part said
// "instead".
TEST(NotesReader, TimesAndSidesFromTheMotion) {
  const test::Clip kick = test::load_clip("kick", "cmu-daz/martial/03.bvh", 13.5, 16.5);
  const auto standing = ops_of(kick, "bend the standing knee a bit more at the top", "a martial artist kicks");
  ASSERT_EQ(standing.size(), 1u);
  // The kicking foot's top: a foot on the other side from the standing knee, at its highest.
  const std::string& foot = standing[0].time.joint;
  EXPECT_TRUE(foot == "left_foot" || foot == "right_foot") << foot;
  EXPECT_NE(standing[0].joint.substr(0, 4), foot.substr(0, 4));
  EXPECT_EQ(standing[0].time.moment, "highest");
  const test::Clip bow = test::load_clip("bow", "bandai-eval/dataset-1_bow_normal_001.bvh", 0, 0);
  const auto after = ops_of(bow, "slower after the bow", "a man bows");
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(after[0].time.fn, program::TimeFn::kAfterJoint);
  EXPECT_EQ(after[0].time.moment, "lowest");
  const auto hold = ops_of(bow, "bow deeper and hold it", "a man bows");
  ASSERT_EQ(hold.size(), 2u);
  EXPECT_EQ(hold[1].speed, "pause");
  EXPECT_EQ(hold[1].time, hold[0].time);                                    // at the bottom the first change deepens
  const auto stay = ops_of(bow, "remain down a bit longer", "a man bows");  // a pause where it is down
  ASSERT_EQ(stay.size(), 1u);
  EXPECT_EQ(stay[0].speed, "pause");
  EXPECT_EQ(stay[0].time.moment, "lowest");
  const test::Clip guide = test::load_clip("guide", "bandai-eval/dataset-1_guide_normal_001.bvh", 0, 0);
  const auto further = ops_of(guide, "arm out further", "a person gestures with an arm to show the way");
  ASSERT_EQ(further.size(), 1u);
  EXPECT_EQ(further[0].time.moment, "furthest_from_body");
  const test::Clip punch = test::load_clip("punch", "bandai-eval/dataset-1_punch_normal_002.bvh", 0, 0);
  const auto hand = ops_of(punch, "move the hand further forward", "a person punches");
  ASSERT_EQ(hand.size(), 1u);
  EXPECT_EQ(hand[0].joint.substr(0, 4), hand[0].time.joint.substr(0, 4));
  EXPECT_EQ(hand[0].time.moment, "furthest_from_body");
  // "with the elbows instead" after "bend the knees": the same change on the part it names.
  const test::Clip walk = test::load_clip("walk", "cmu-cc/007_11.bvh", 0, 0);
  llm::RuleTranslator rules;
  auto s = Session::from_canonical(walk.canonical, walk.body_height);
  ASSERT_TRUE(s.ok());
  ASSERT_TRUE(s->edit("bend the knees", rules, "a person walks").ok());
  TranslationRequest req{"with the elbows instead", "a person walks", &*s};
  auto t = rules.translate(req);
  ASSERT_TRUE(t.ok() && t->kind == Translation::Kind::kProgram);
  ASSERT_EQ(t->program.ops.size(), 2u);
  EXPECT_EQ(t->program.ops[0].joint, "left_elbow");
  EXPECT_EQ(t->program.ops[0].direction, "flex");
  EXPECT_EQ(t->program.load, "motion_0");  // in place of the last edit, not on top of it
}

// The describe stage (docs/NATURAL_LANGUAGE.md, "The notes reader"): a description of the problem
// becomes its fix, read through WordNet (a gaze below the head, a comparison to a made thing, a
// short stretch of time), and an order keeps its words.
TEST(NotesReader, DescribeStageReadsTheProblemAsItsFix) {
  ASSERT_TRUE(llm::nlp::wordnet_ready());
  using llm::detail::read_described_motion;
  using llm::detail::tokenize;
  const auto read = [](const std::string& note, const std::string& ctx = "") {
    return read_described_motion(tokenize(note), nullptr, ctx);
  };
  EXPECT_EQ(read("his chin is on his chest"), tokenize("look up"));
  EXPECT_EQ(read("her eyes stay on the ground the whole time"), tokenize("look up the whole time"));
  EXPECT_EQ(read("stop looking at the ground"), tokenize("look up"));
  // Orders, and what a director may ask for, keep their words.
  EXPECT_EQ(read("look at the floor"), tokenize("look at the floor"));
  EXPECT_EQ(read("eyes to the floor"), tokenize("eyes to the floor"));
  EXPECT_EQ(read("she keeps looking at her feet"), tokenize("she keeps looking at her feet"));
  EXPECT_EQ(read("his eyes are on the floor, raise the chin"), tokenize("his eyes are on the floor, raise the chin"));
  // A limit on the amount; a comparison to a made thing; a comparing clause as the reason.
  EXPECT_EQ(read("the hops higher, but not too much"), tokenize("the hops higher slightly"));
  EXPECT_EQ(read("he walks stiff like a robot"), tokenize("he walks too stiff"));
  EXPECT_EQ(read("kick high like a ninja"), tokenize("kick high like a ninja"));
  EXPECT_EQ(read("the squat is too shallow, it looks like a curtsy"), tokenize("the squat is too shallow"));
  // A state held for a moment is a pause; the finish of the context's only movement is the end.
  EXPECT_EQ(read("keep it up there a second at the top"), tokenize("linger there at the top"));
  EXPECT_EQ(read("keep it up there a bit"), tokenize("keep it up there a bit"));  // "a bit" is an amount
  EXPECT_EQ(read("pause once the bow is done", "a man bows"), tokenize("pause at the end"));
  EXPECT_EQ(read("pause once the kick is done", "a fighter kicks and punches"),
            tokenize("pause once the kick is done"));
  EXPECT_EQ(read("pause once the kick is done", "a fighter does two kicks"), tokenize("pause once the kick is done"));
  // The progressive of a sag or a hunch is its present tense, which the description stage reads.
  EXPECT_EQ(read("her shoulders are hanging"), tokenize("her shoulders hangs"));
  EXPECT_EQ(read("his feet are sliding"), tokenize("his feet are sliding"));  // the grammar's own note
  // A limb's share of an action is its reach; leaving the ground on a jump is the jump.
  EXPECT_EQ(read("more leg in the kicks"), tokenize("more reach in the kicks"));
  EXPECT_EQ(read("she barely leaves the ground", "a girl jumps"), tokenize("she barely jumps"));
  EXPECT_EQ(read("when she leaves the ground, arms up", "a girl jumps"),
            tokenize("when she leaves the ground, arms up"));  // a time keeps its moment
  // "in" the movement the context names is the whole motion, not the direction "in".
  EXPECT_EQ(read("elbows higher in this routine", "a dancer does a routine"), tokenize("elbows higher"));
  EXPECT_EQ(read("knees up during the jump", "a boy does a jump"), tokenize("knees up during the jump"));
  // A part fastened to the trunk (WordNet: glue, stick, lock are ways to attach or fasten) goes out.
  EXPECT_EQ(read("her elbows are stuck to her body"), tokenize("her elbows out"));
  EXPECT_EQ(read("his arms seem locked to his sides"), tokenize("his arms out"));
  EXPECT_EQ(read("his arms are raised to his sides"), tokenize("his arms are raised to his sides"));
  // A phase named by a WordNet sense-mate of the end or the beginning; a gaze at what is above.
  EXPECT_EQ(read("lean back at the close"), tokenize("lean back at the end"));
  EXPECT_EQ(read("at the outset raise the arms"), tokenize("at the start raise the arms"));
  EXPECT_EQ(read("she gazes up at the ceiling"), tokenize("she look up"));
  // A movement's state through WordNet, before the tokens stage: the problem's opposite.
  std::vector<std::string> notes;
  EXPECT_EQ(llm::detail::read_described_state(tokenize("the squat is a bit shallow"), &notes),
            tokenize("the squat is a bit lower"));
  EXPECT_EQ(notes.size(), 1u);
  EXPECT_EQ(llm::detail::read_described_state(tokenize("when the hips are highest, tuck"), nullptr),
            tokenize("when the hips are highest, tuck"));
  EXPECT_EQ(llm::detail::read_described_state(tokenize("keep the squat shallow"), nullptr),
            tokenize("keep the squat shallow"));
  EXPECT_TRUE(llm::detail::short_time_noun("moment"));
  EXPECT_TRUE(llm::detail::short_time_noun("seconds"));
  EXPECT_FALSE(llm::detail::short_time_noun("bit"));
  EXPECT_FALSE(llm::detail::short_time_noun("elbow"));
}

// The same readings as programs on real clips: the change at the motion's own phase, every time
// the note speaks of the action in the plural.
TEST(NotesReader, DescriptionsBecomeChangesAtTheMotionsPhases) {
  const test::Clip walk = test::load_clip("walk", "cmu-cc/007_02.bvh", 0, 0);
  const auto gaze = ops_of(walk, "his gaze is fixed on the floor", "a person walks");
  ASSERT_EQ(gaze.size(), 1u);
  EXPECT_EQ(gaze[0].joint, "head");
  EXPECT_EQ(gaze[0].direction, "extend");
  const auto hang = ops_of(walk, "her head is hanging the whole walk", "a person walks");
  ASSERT_EQ(hang.size(), 1u);
  EXPECT_EQ(hang[0].joint, "head");
  EXPECT_EQ(hang[0].direction, "extend");
  const test::Clip hops = test::load_clip("hops", "cmu-mb/131_03.bvh", 0, 0);
  const auto small = ops_of(hops, "his hops look small", "a man hops in michael jackson style");
  ASSERT_EQ(small.size(), 1u);
  EXPECT_EQ(small[0].joint, "waist");
  EXPECT_EQ(small[0].direction, "up");
  EXPECT_EQ(small[0].time.moment, "highest");
  EXPECT_EQ(small[0].time.occurrence, "all");
  // "on the punches" is the time of the change (the punch), not every punch.
  const test::Clip punches = test::load_clip("punches", "bandai-eval/dataset-1_punch_normal_002.bvh", 0, 0);
  const auto reach = ops_of(punches, "a little less arm on the punches", "a boxer throws punches");
  ASSERT_EQ(reach.size(), 1u);
  EXPECT_EQ(reach[0].direction, "backward");
  EXPECT_EQ(reach[0].time.moment, "furthest_from_body");
  EXPECT_EQ(reach[0].time.occurrence, "");
  const test::Clip raise = test::load_clip("raise", "bandai-eval/dataset-2_raise-up-left-hand_normal_001.bvh", 0, 0);
  const auto stay =
      ops_of(raise, "when the hand is at the top let it stay there a moment", "a person raises the left hand");
  ASSERT_EQ(stay.size(), 1u);
  EXPECT_EQ(stay[0].speed, "pause");
  EXPECT_EQ(stay[0].time.joint, "left_hand");
  EXPECT_EQ(stay[0].time.moment, "highest");
  const test::Clip wave = test::load_clip("byebye", "bandai-eval/dataset-1_byebye_normal_001.bvh", 0, 0);
  const auto over = ops_of(wave, "pause when the wave is over", "a person waves goodbye");
  ASSERT_EQ(over.size(), 1u);
  EXPECT_EQ(over[0].time.moment, "end_of_motion");
  const test::Clip rond = test::load_clip("rond", "cmu-cc/005_08.bvh", 0, 0);
  const auto leg =
      ops_of(rond, "raise the leg more during the rond de jambe", "a dancer does a rond de jambe in the air");
  ASSERT_EQ(leg.size(), 1u);
  EXPECT_EQ(leg[0].time.joint, leg[0].joint);  // at that foot's own highest
  EXPECT_EQ(leg[0].time.moment, "highest");
  // The top of a movement the context names, unknown to the grammar, is the body's highest point.
  const test::Clip jete = test::load_clip("jete", "cmu-cc/005_16.bvh", 0, 0);
  const auto peak =
      ops_of(jete, "freeze at the height of the jete", "a dancer does a coupe dessous and a turning jete");
  ASSERT_EQ(peak.size(), 1u);
  EXPECT_EQ(peak[0].speed, "pause");
  EXPECT_EQ(peak[0].time.joint, "waist");
  EXPECT_EQ(peak[0].time.moment, "highest");
  // "the shot" on a player who shoots is that movement (the raise's top), not a punch.
  const test::Clip shot = test::load_clip("shot", "cmu-cc/006_14.bvh", 0, 0);
  const auto after_shot = ops_of(shot, "slower after the shot", "a player does a crossover dribble and shoots");
  ASSERT_EQ(after_shot.size(), 1u);
  EXPECT_EQ(after_shot[0].time.fn, program::TimeFn::kAfterJoint);
  EXPECT_EQ(after_shot[0].time.moment, "highest");
  // A scoop is done with the hands: its way back up is after the hand's lowest.
  const test::Clip scoop = test::load_clip("scoop", "cmu-cc/002_06.bvh", 0, 6);
  const auto up = ops_of(scoop, "slower on the way up", "a man bends over and scoops something up");
  ASSERT_EQ(up.size(), 1u);
  EXPECT_EQ(up[0].time.fn, program::TimeFn::kAfterJoint);
  EXPECT_NE(up[0].time.joint.find("hand"), std::string::npos) << up[0].time.joint;
  EXPECT_EQ(up[0].time.moment, "lowest");
  const test::Clip mj = test::load_clip("mj walk", "cmu-mb/131_02.bvh", 0, 0);
  const auto bounce = ops_of(mj, "his hips bounce too much with every stride", "a man walks in michael jackson style");
  ASSERT_EQ(bounce.size(), 1u);
  EXPECT_EQ(bounce[0].joint, "waist");
  EXPECT_EQ(bounce[0].direction, "down");
  EXPECT_EQ(bounce[0].time.occurrence, "all");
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

namespace meo {
namespace {

// The translation of `note` on a session of `c` after `history` was edited in it (each a note); the
// kind is checked by the caller.
Translation after_history(const test::Clip& c, const std::vector<std::string>& history, const std::string& note,
                          const std::string& ctx) {
  llm::RuleTranslator rules;
  auto s = Session::from_canonical(c.canonical, c.body_height);
  EXPECT_TRUE(s.ok());
  for (const std::string& h : history) EXPECT_TRUE(s->edit(h, rules, ctx).ok()) << h;
  auto t = rules.translate(TranslationRequest{note, ctx, &*s});
  EXPECT_TRUE(t.ok()) << note;
  return t.ok() ? *t : Translation{};
}

// Negation whose opposite is the fix (docs/NATURAL_LANGUAGE.md, "Two changes, negation,
// descriptions, follow-ups"): a gaze at a place below the head is the head down, so its negation
// is the head up, whoever leads it; "don't want it bent" straightens; "not crouching so low" stands
// taller; "no knee bend" straightens the knees.
TEST(NotesReader, NegatedGazesPosturesAndWants) {
  const test::Clip walk = test::load_clip("walk", "cmu-cc/002_01.bvh", 0, 0);
  for (const char* note :
       {"he shouldn't be staring at his feet", "stop looking at the floor", "quit staring at the ground",
        "don't stare at his feet", "no more looking down at the floor", "she should not be staring at the floor"}) {
    const auto ops = ops_of(walk, note, "a person walks");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "head") << note;
    EXPECT_EQ(ops[0].direction, "extend") << note;
  }
  const auto eyes = ops_of(walk, "eyes up, don't look at your feet", "a person walks");  // one change, said twice
  EXPECT_EQ(eyes.size(), 1u);
  for (const char* note : {"i dont want the knees bent", "not bending the knees so much"}) {
    const auto ops = ops_of(walk, note, "a person walks");
    ASSERT_EQ(ops.size(), 2u) << note;
    EXPECT_EQ(ops[0].direction, "extend") << note;
  }
  const auto lean = ops_of(walk, "we don't want him leaning forward", "a person walks");
  ASSERT_EQ(lean.size(), 1u);
  EXPECT_EQ(lean[0].direction, "extend");
  for (const char* note : {"not crouching so low", "not squatting so deep"}) {
    const auto ops = ops_of(walk, note, "a person walks");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "waist") << note;
    EXPECT_EQ(ops[0].direction, "up") << note;
  }
  const test::Clip scoop = test::load_clip("scoop", "cmu-cc/002_06.bvh", 0, 0);
  const auto only = ops_of(scoop, "no knee bend when he scoops, only the back", "a person bends over and scoops");
  ASSERT_EQ(only.size(), 3u);
  EXPECT_EQ(only[0].direction, "extend");
  EXPECT_EQ(only[2].joint, "waist");
  EXPECT_EQ(only[2].direction, "flex");
}

// Follow-ups that refine or correct the last edit: the part instead ("not the knees, the back"),
// both sides, an occurrence with what the note does not ask left out, the speed undone, and a
// change asked of motion_0.
TEST(NotesReader, ConversationFollowUps) {
  const test::Clip scoop = test::load_clip("scoop", "cmu-cc/002_06.bvh", 0, 0);
  const auto back = after_history(scoop, {"bend the knees more when he scoops"}, "not the knees, the back",
                                  "a person bends over and scoops something up");
  ASSERT_EQ(back.kind, Translation::Kind::kProgram);
  ASSERT_EQ(back.program.ops.size(), 1u);
  EXPECT_EQ(back.program.ops[0].joint, "waist");
  EXPECT_EQ(back.program.load, "motion_0");  // in place of the last edit
  const test::Clip walk = test::load_clip("walk", "cmu-cc/002_01.bvh", 0, 0);
  const auto both = after_history(walk, {"raise the left hand"}, "do both", "a person walks");
  ASSERT_EQ(both.kind, Translation::Kind::kProgram);
  EXPECT_EQ(both.program.ops.size(), 2u);
  const auto knees = after_history(walk, {"bend the left knee"}, "both knees", "a person walks");
  ASSERT_EQ(knees.kind, Translation::Kind::kProgram);
  EXPECT_EQ(knees.program.ops.size(), 2u);
  const auto way = after_history(walk, {"lean forward"}, "not forward, back", "a person walks");
  ASSERT_EQ(way.kind, Translation::Kind::kProgram);
  ASSERT_EQ(way.program.ops.size(), 1u);
  EXPECT_EQ(way.program.ops[0].direction, "extend");
  const test::Clip punch = test::load_clip("punch", "bandai-eval/dataset-1_punch_normal_001.bvh", 0, 0);
  const auto every =
      after_history(punch, {"punch further"}, "every punch please, not just the one", "a person punches");
  ASSERT_EQ(every.kind, Translation::Kind::kProgram);
  EXPECT_EQ(every.program.ops[0].time.occurrence, "all");
  const auto speed =
      after_history(walk, {"faster", "way faster than that"}, "nah go back to the original speed", "a person walks");
  ASSERT_EQ(speed.kind, Translation::Kind::kRestore);
  EXPECT_EQ(speed.restore, 0);
  // An edit of another kind after the speed change: the speed alone cannot be undone by a restore.
  const auto mixed =
      after_history(walk, {"faster", "raise the left hand"}, "back to the original speed", "a person walks");
  EXPECT_NE(mixed.kind, Translation::Kind::kRestore);
  const test::Clip jump = test::load_clip("jump", "cmu-cc/001_01.bvh", 2.4, 5.0);
  const auto first = after_history(jump, {"jump higher", "slower in the air"},
                                   "go back to the first one and make it slower", "a person jumps forward");
  ASSERT_EQ(first.kind, Translation::Kind::kProgram);
  EXPECT_EQ(first.program.load, "motion_0");
  ASSERT_EQ(first.program.ops.size(), 1u);
  EXPECT_EQ(first.program.ops[0].speed, "slow");
}

// Durations said of a movement, two changes without a joiner or with a typo, and notes about
// delivery, which name nothing of the body (docs/NATURAL_LANGUAGE.md, "The notes reader").
TEST(NotesReader, DurationsTwoChangesAndRefusals) {
  const test::Clip raise = test::load_clip("raise", "bandai-eval/dataset-2_raise-up-right-hand_normal_001.bvh", 0, 0);
  for (const char* note : {"take longer getting the hand up", "take more time raising the arm"}) {
    const auto ops = ops_of(raise, note, "a person raises the right hand");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].speed, "slow") << note;
    EXPECT_EQ(ops[0].time.fn, program::TimeFn::kBeforeJoint) << note;  // on the way up
  }
  const test::Clip kick = test::load_clip("kick1", "bandai-eval/dataset-1_kick_normal_001.bvh", 0, 0);
  const auto drawn = ops_of(kick, "draw the kick out", "a person kicks");
  ASSERT_EQ(drawn.size(), 1u);
  EXPECT_EQ(drawn[0].speed, "slow");
  const test::Clip wave = test::load_clip("wave", "bandai-eval/dataset-1_byebye_normal_001.bvh", 0, 0);
  const auto end = ops_of(wave, "freeze for a beat when the wave finishes", "a person waves goodbye");
  ASSERT_EQ(end.size(), 1u);
  EXPECT_EQ(end[0].time.moment, "end_of_motion");
  for (const char* note : {"kick hihger adn faster", "kik higher annd faster", "kick higher faster"}) {
    const auto two = ops_of(kick, note, "a person kicks");
    ASSERT_EQ(two.size(), 2u) << note;
  }
  const test::Clip martial = test::load_clip("martial", "cmu-daz/martial/05.bvh", 0, 0);
  const auto pair = ops_of(martial, "punches faster kicks higher", "a person does martial arts kicks and punches");
  ASSERT_EQ(pair.size(), 2u);
  // The context's own movement is no change of place ("dribble" is "drip" in WordNet); its prop is
  // moved by the hand.
  const test::Clip dribble = test::load_clip("dribble", "cmu-cc/006_02.bvh", 0, 0);
  const auto low = ops_of(dribble, "dribble lower", "a player dribbles a basketball forward");
  ASSERT_EQ(low.size(), 1u);
  EXPECT_EQ(low[0].joint.substr(low[0].joint.size() - 4), "hand");
  EXPECT_EQ(low[0].direction, "down");
  llm::RuleTranslator rules;
  auto s = Session::from_canonical(kick.canonical, kick.body_height);
  ASSERT_TRUE(s.ok());
  for (const char* note : {"render it at 4k and send to the client", "send this to the director for approval"}) {
    auto t = rules.translate(TranslationRequest{note, "a person kicks", &*s});
    ASSERT_TRUE(t.ok());
    EXPECT_EQ(t->kind, Translation::Kind::kNotUnderstood) << note;
  }
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// The translation the rule translator makes of `note` on a fresh session of `c`.
Translation reading_of(const test::Clip& c, const std::string& note, const std::string& ctx) {
  llm::RuleTranslator rules;
  auto s = Session::from_canonical(c.canonical, c.body_height);
  EXPECT_TRUE(s.ok());
  auto t = rules.translate(TranslationRequest{note, ctx, &*s});
  EXPECT_TRUE(t.ok()) << note;
  return t.ok() ? *t : Translation{};
}

// The fallback stage (docs/NATURAL_LANGUAGE.md, "The notes reader"): a note every other reading
// refused gets a best reading from what it still says, with the assumption in its message; a note
// that names nothing of the body still refuses, and a note the grammar reads is not touched.
TEST(NotesReader, FallbackGivesABestReadingOfARefusedNote) {
  const test::Clip raise = test::load_clip("raise", "bandai-eval/dataset-2_raise-up-right-hand_normal_001.bvh", 0, 0);
  const test::Clip kick = test::load_clip("kick", "bandai-eval/dataset-1_kick_normal_001.bvh", 0, 0);
  const test::Clip punch = test::load_clip("punch", "bandai-eval/dataset-1_punch_normal_002.bvh", 0, 0);
  const test::Clip bow = test::load_clip("bow", "bandai-eval/dataset-1_bow_normal_001.bvh", 0, 0);
  const test::Clip walk = test::load_clip("walk", "cmu-cc/007_02.bvh", 0, 0);
  const test::Clip jump = test::load_clip("jump", "cmu-cc/001_01.bvh", 2.4, 5.0);
  struct Case {
    const test::Clip* clip;
    const char* ctx;
    const char* note;
    program::OpKind kind;
    const char* joint;  // the first op's joint starts with it
    const char* dir;
  };
  const Case cases[] = {
      // A degree of the motion's limb: more or less of the movement at its extreme.
      {&raise, "a person raises the right hand", "more hand", program::OpKind::kTranslate, "right_hand", "up"},
      {&raise, "a person raises the right hand", "bigger on the hand", program::OpKind::kTranslate, "right_hand", "up"},
      {&kick, "a person kicks", "the foot, way more", program::OpKind::kTranslate, "right_foot", "up"},
      {&punch, "a person punches", "the fist needs a lot more", program::OpKind::kTranslate, "right_hand", "forward"},
      {&punch, "a person punches", "a little less arm on the jabs", program::OpKind::kTranslate, "right_hand",
       "backward"},
      {&bow, "a man bows", "more from the waist", program::OpKind::kRotate, "waist", "flex"},
      // The floor with a word of leaving it: the height, not a pin.
      {&jump, "a person does a forward jump", "he barely leaves the ground", program::OpKind::kTranslate, "waist",
       "up"},
      // A topic taken up by a pronoun; a verb with a degree; a rarer WordNet sense; a state undone.
      {&kick, "a person kicks", "just the leg that kicks, bring it up more", program::OpKind::kTranslate, "right_foot",
       "up"},
      {&walk, "a person walks", "the belly bounces too much with each step", program::OpKind::kTranslate, "waist",
       "down"},
      {&raise, "a person raises the right hand", "the hand should mount to the sky", program::OpKind::kTranslate,
       "right_hand", "up"},
      {&walk, "a person walks", "his head is hanging", program::OpKind::kRotate, "head", "extend"},
      // A part held fast to the floor: the fix takes it away (the gaze up).
      {&walk, "a person walks", "his eyes are pinned to the floor the whole walk", program::OpKind::kRotate, "head",
       "extend"},
  };
  for (const Case& c : cases) {
    const Translation t = reading_of(*c.clip, c.note, c.ctx);
    ASSERT_EQ(t.kind, Translation::Kind::kProgram) << c.note << ": " << t.message;
    ASSERT_FALSE(t.program.ops.empty()) << c.note;
    const program::Op& op = t.program.ops.front();
    EXPECT_EQ(op.kind, c.kind) << c.note;
    EXPECT_EQ(op.joint.rfind(c.joint, 0), 0u) << c.note << ": " << op.joint;
    EXPECT_EQ(op.direction, c.dir) << c.note;
    // The assumption is said (by this stage, or by an earlier one that now reads the note).
    EXPECT_FALSE(t.assumptions.empty()) << c.note << ": " << t.message;
  }
  // The stage on its own says how it read the note.
  {
    auto s = Session::from_canonical(raise.canonical, raise.body_height);
    ASSERT_TRUE(s.ok());
    const auto best =
        llm::detail::read_best_guess(TranslationRequest{"more hand", "a person raises the right hand", &*s});
    ASSERT_TRUE(best.has_value());
    EXPECT_NE(best->message.find("read \"more hand\" as \"raise the hand higher\""), std::string::npos)
        << best->message;
    EXPECT_FALSE(llm::detail::read_best_guess(TranslationRequest{"make the render brighter", "", &*s}).has_value());
  }
  // Nothing of the body: the refusal stands.
  for (const char* note : {"make the render brighter", "his shirt should be red", "the sky needs more blue",
                           "louder sound on the hit", "the costume needs more colour"}) {
    EXPECT_EQ(reading_of(punch, note, "a person punches").kind, Translation::Kind::kNotUnderstood) << note;
  }
  // A WordNet sense of speed said of the motion; a camera that is slow is no speed of the motion.
  const Translation drags = reading_of(walk, "the whole thing drags on", "a person walks");
  ASSERT_EQ(drags.kind, Translation::Kind::kProgram) << drags.message;
  ASSERT_EQ(drags.program.ops.size(), 1u);
  EXPECT_EQ(drags.program.ops[0].kind, program::OpKind::kChangeSpeed);
  EXPECT_EQ(drags.program.ops[0].speed, "slow");
  EXPECT_EQ(reading_of(walk, "the camera pans too slowly", "a person walks").kind, Translation::Kind::kNotUnderstood);
  // A light verb ("keep") or a word said of a part ("relaxed") is no speed of the motion.
  const Translation relaxed = reading_of(walk, "keep the shoulders relaxed", "a person walks");
  for (const program::Op& o : relaxed.program.ops) EXPECT_NE(o.kind, program::OpKind::kChangeSpeed) << relaxed.message;
  // A note the grammar reads is not the fallback's.
  const Translation plain = reading_of(raise, "raise the hand higher", "a person raises the right hand");
  EXPECT_EQ(plain.message.find("as \""), std::string::npos) << plain.message;
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// A negated change with no degree word is undone by its WordNet concept's opposite: a negated verb
// the negation's own table does not hold ("drop", "droop", "dip"), "no" or "not a" before a change
// ("no rush", "not a sprint"), and a negation after a subject that is a part ("her head shouldnt").
TEST(NotesReader, NegatedChangesTurnThroughTheirConcept) {
  const test::Clip walk = test::load_clip("walk", "cmu-cc/002_01.bvh", 0, 0);
  for (const char* note : {"he's in no rush", "no hurry", "take longer, he's in no rush",
                           "not so fast, its a jog not a sprint", "its a stroll, not a sprint"}) {
    const auto ops = ops_of(walk, note, "a person walks");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].kind, program::OpKind::kChangeSpeed) << note;
    EXPECT_EQ(ops[0].speed, "slow") << note;
  }
  for (const char* note : {"don't drop the left hand", "dont let the left hand sag", "never drop the left hand"}) {
    const auto ops = ops_of(walk, note, "a person walks");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "left_hand") << note;
    EXPECT_EQ(ops[0].direction, "up") << note;
  }
  for (const char* note : {"her head shouldnt be looking down", "his head shouldn't be looking down the whole time",
                           "don't let the head droop"}) {
    const auto ops = ops_of(walk, note, "a person walks");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "head") << note;
    EXPECT_EQ(ops[0].direction, "extend") << note;
  }
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// A context that puts the body on one leg ("an arabesque on the right leg", "balances on the left
// foot") names the standing leg: a leg the note gives no side is the other one, the one the
// movement raises, and "the standing knee" is the one it names.
TEST(NotesReader, TheLegTheContextStandsOnIsTheSupport) {
  const test::Clip arabesque = test::load_clip("arabesque", "cmu-cc/005_07.bvh", 4.8, 6.2);
  for (const char* ctx : {"a ballet dancer goes into an arabesque on the right leg",
                          "a dancer balances on the right foot", "she stands on her right leg and lifts the other"}) {
    for (const char* note :
         {"arabesque leg higher", "lift the working leg more", "the raised leg higher", "raise the leg higher"}) {
      const auto ops = ops_of(arabesque, note, ctx);
      ASSERT_FALSE(ops.empty()) << note << " / " << ctx;
      EXPECT_EQ(ops[0].joint.rfind("left_", 0), 0u) << note << " / " << ctx << ": " << ops[0].joint;
    }
    for (const char* note : {"straighten the standing knee", "bend the supporting knee a bit"}) {
      const auto ops = ops_of(arabesque, note, ctx);
      ASSERT_EQ(ops.size(), 1u) << note << " / " << ctx;
      EXPECT_EQ(ops[0].joint, "right_knee") << note << " / " << ctx;
    }
  }
  // A kick with the right leg keeps the right leg as the acting one.
  const auto kick = ops_of(arabesque, "the leg higher", "a front kick with the right leg");
  ASSERT_FALSE(kick.empty());
  EXPECT_EQ(kick[0].joint.rfind("right_", 0), 0u) << kick[0].joint;
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// Chat spellings: a lone "l" / "r" before a body part is the side's initial ("l hand", "the r
// knee"), a lone "n" between words is "and", "u" is "you".
TEST(NotesReader, LoneLettersAreSidesAndJoiners) {
  const test::Clip walk = test::load_clip("walk", "cmu-cc/002_01.bvh", 0, 0);
  const std::pair<const char*, const char*> cases[] = {
      {"l hand higher", "left_hand"},     {"r foot lower", "right_foot"},  {"bend the l knee more", "left_knee"},
      {"raise the r hand", "right_hand"}, {"lift ur l foot", "left_foot"}, {"r arm higher pls", "right_hand"}};
  for (const auto& [note, joint] : cases) {
    const auto ops = ops_of(walk, note, "a person walks");
    ASSERT_FALSE(ops.empty()) << note;
    EXPECT_NE(ops[0].joint.find(std::string(joint).substr(0, std::string(joint).find('_'))), std::string::npos)
        << note << ": " << ops[0].joint;
  }
  const auto two = ops_of(walk, "raise the r hand n bend the l knee", "a person walks");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].joint, "right_hand");
  EXPECT_EQ(two[1].joint, "left_knee");
  EXPECT_EQ(two[1].direction, "flex");
  const auto you = ops_of(walk, "keep the l hand up when u step", "a person walks");
  ASSERT_FALSE(you.empty());
  EXPECT_EQ(you[0].joint, "left_hand");
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// A speed said of a limb's path ("snap the foot back quicker", "bring the hand home faster") asks
// for the speed of that movement, not a change of place: the way back after the action's extreme,
// the way out during it.
TEST(NotesReader, ASpeedSaidOfALimbsPathIsTheSpeed) {
  const test::Clip kick = test::load_clip("kick", "bandai-eval/dataset-1_kick_normal_001.bvh", 1.0, 3.2);
  const test::Clip punch = test::load_clip("punch", "bandai-eval/dataset-1_punch_normal_002.bvh", 3.0, 4.5);
  struct Case {
    const test::Clip* clip;
    const char* ctx;
    const char* note;
    const char* speed;
    bool after;  // the way back: starts after the action's extreme
  };
  const Case cases[] = {
      {&kick, "a right front kick from a guard", "snap the foot back quicker", "fast", true},
      {&kick, "a right front kick from a guard", "bring the leg back down faster", "fast", true},
      {&kick, "a right front kick from a guard", "pull the foot home faster", "fast", true},
      {&kick, "a right front kick from a guard", "snap the leg out faster", "fast", false},
      {&punch, "a boxer throws a right punch", "pull the hand back faster", "fast", true},
      {&punch, "a boxer throws a right punch", "bring the fist home quicker", "fast", true},
      {&punch, "a boxer throws a right punch", "bring the fist back slower", "slow", true},
  };
  for (const Case& c : cases) {
    const auto ops = ops_of(*c.clip, c.note, c.ctx);
    ASSERT_EQ(ops.size(), 1u) << c.note;
    EXPECT_EQ(ops[0].kind, program::OpKind::kChangeSpeed) << c.note;
    EXPECT_EQ(ops[0].speed, c.speed) << c.note;
    EXPECT_EQ(ops[0].time.fn == program::TimeFn::kAfterJoint, c.after) << c.note;
  }
  // A change of place said with its speed keeps both ("kick higher and faster").
  const auto both = ops_of(kick, "bring the foot higher and faster", "a right front kick from a guard");
  EXPECT_EQ(both.size(), 2u);
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// Verbs read the way the body does them: a stretch up done with a hand is its reach; a stretch of
// the limb named by its action ("the jab arm") straightens it, "out" being the way it already goes;
// a foot that is the subject of "point" turns at the ankle; the context's movement said as the
// order's verb ("chop lower" on a chop) is that movement, done with the hands that hold the sword.
TEST(NotesReader, VerbsReadTheWayTheBodyDoesThem) {
  const test::Clip raise = test::load_clip("respond", "bandai-eval/dataset-1_respond_normal_001.bvh", 0, 0);
  for (const char* note : {"stretch up more with that hand", "stretch up with the arm", "stretch up with the hand more",
                           "stretch up higher with the hand"}) {
    const auto ops = ops_of(raise, note, "a person raises a hand to answer a question");
    ASSERT_FALSE(ops.empty()) << note;
    EXPECT_NE(ops[0].joint, "waist") << note;
    EXPECT_TRUE(ops[0].direction == "up" || ops[0].direction == "flex") << note << ": " << ops[0].direction;
  }
  const test::Clip jab = test::load_clip("jab", "bandai-eval/dataset-1_punch_normal_001.bvh", 2.0, 3.0);
  for (const char* note : {"stretch the jab arm out fully", "stretch the punching arm out", "stretch the punching arm",
                           "stretch the jab arm out more"}) {
    const auto ops = ops_of(jab, note, "a left jab");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "left_elbow") << note;
    EXPECT_EQ(ops[0].direction, "extend") << note;
  }
  const auto wide = ops_of(jab, "stretch the arms out to the side", "a left jab");  // a direction stays
  ASSERT_FALSE(wide.empty());
  EXPECT_NE(wide[0].direction, "extend");
  const test::Clip kick = test::load_clip("kick", "cmu-daz/martial/03.bvh", 2.5, 4.5);
  for (const char* note :
       {"the kicking foot should point more", "the foot should point more at the extreme",
        "the foot needs to point more", "his foot should be more pointed", "the toes should point more"}) {
    const auto ops = ops_of(kick, note, "martial artist does a front kick");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint.substr(ops[0].joint.find('_') + 1), "foot") << note;
    EXPECT_EQ(ops[0].kind, program::OpKind::kRotate) << note;
    EXPECT_EQ(ops[0].direction, "extend") << note;
  }
  const test::Clip chop = test::load_clip("chop", "cmu-cc/002_07.bvh", 2.3, 4.3);
  for (const char* note : {"chop lower", "chop down lower"}) {
    const auto ops = ops_of(chop, note, "a person chops down with a two-handed sword");
    ASSERT_FALSE(ops.empty()) << note;
    EXPECT_NE(ops[0].joint, "head") << note;
    EXPECT_NE(ops[0].joint.find("hand"), std::string::npos) << note << ": " << ops[0].joint;
  }
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// A body word before an action noun that is no limb of that action names where the action lands
// ("a head kick", "a body kick", "a face punch"), not the part to change.
TEST(NotesReader, ABodyWordBeforeAnActionIsItsTarget) {
  const test::Clip kick = test::load_clip("kick", "cmu-daz/martial/07.bvh", 5.6, 7.3);
  for (const char* note :
       {"dont kick so high its a body kick not a head kick", "lower the kick, its a body kick",
        "its a body kick so kick lower", "lower, its no head kick", "kick lower, more of a body kick"}) {
    const auto ops = ops_of(kick, note, "a high right kick");
    ASSERT_FALSE(ops.empty()) << note;
    EXPECT_NE(ops[0].joint, "head") << note;
    EXPECT_NE(ops[0].joint, "chest") << note;
  }
  // A limb of the action before it still names that limb ("the knee strike", "a left foot kick").
  const auto knee = ops_of(kick, "bend the knee more on the kick", "a high right kick");
  ASSERT_FALSE(knee.empty());
  EXPECT_NE(knee[0].joint.find("knee"), std::string::npos);
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// A place said right after the action's verb, with no limb named, places the limb that does the
// action ("wave over your head": the waving hand above the head); a place after "not" says where
// the note does not want it and is left out; "the empty hand" is the one that holds nothing.
TEST(NotesReader, APlaceAfterTheActionIsItsLimbs) {
  const test::Clip wave = test::load_clip("wave", "bandai-eval/dataset-2_wave-left-hand_elderly_001.bvh", 0, 0);
  for (const char* note : {"wave over your head", "wave over your head, not in front of your face",
                           "wave above the head, not by the chest", "wave above his head",
                           "wave over the head not in front of the face"}) {
    const auto ops = ops_of(wave, note, "an old man waves with his left hand");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "left_hand") << note;
    EXPECT_EQ(ops[0].target, "head") << note;
    EXPECT_EQ(ops[0].direction, "above") << note;
  }
  const test::Clip thrust = test::load_clip("thrust", "cmu-cc/002_08.bvh", 3.2, 4.6);
  for (const char* note : {"the empty hand should swing back", "the spare hand back more", "swing the free hand back",
                           "move the empty hand back"}) {
    const auto ops = ops_of(thrust, note, "a sword thrust with the right hand");
    ASSERT_FALSE(ops.empty()) << note;
    EXPECT_EQ(ops[0].joint, "left_hand") << note;
  }
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// A verb of lessening (WordNet: a kind of decrease, lessen or soften: "ease off", "tone down", "cut
// back", "let up", "reduce") before a degree or a change said as a noun asks for less of it.
TEST(NotesReader, AVerbOfLesseningAsksForLess) {
  const test::Clip raise = test::load_clip("raise", "bandai-eval/dataset-2_raise-up-right-hand_normal_001.bvh", 0, 0);
  for (const char* note : {"ease off on how high the hand comes up", "reduce how high the hand goes",
                           "tone down how high the hand goes", "let up on how high the hand goes"}) {
    const auto ops = ops_of(raise, note, "someone raises their right hand");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "right_hand") << note;
    EXPECT_EQ(ops[0].direction, "down") << note;
  }
  const test::Clip walk = test::load_clip("walk", "cmu-cc/002_01.bvh", 0, 0);
  for (const char* note : {"ease off on the knee bend", "cut back on the knee bend", "tone down the knee bend"}) {
    const auto ops = ops_of(walk, note, "a person walks");
    ASSERT_EQ(ops.size(), 2u) << note;
    EXPECT_EQ(ops[0].direction, "extend") << note;
  }
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// Words WordNet reads together or as a degree keep their reading: an adverb before an adjective the
// grammar reads is its degree ("dead straight", not "dead" as a speed), and two words that are one
// WordNet noun ("a split second") are that noun, not each word's own sense ("split": a bottle).
TEST(NotesReader, CompoundsAndDegreeAdverbsKeepTheirReading) {
  const test::Clip jab = test::load_clip("jab", "bandai-eval/dataset-1_punch_normal_001.bvh", 0.5, 1.7);
  for (const char* note : {"punching arm should be dead straight tho", "the punching arm dead straight",
                           "keep the punching arm dead straight", "the jab arm should be perfectly straight"}) {
    const auto ops = ops_of(jab, note, "a boxer throws a jab");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].kind, program::OpKind::kRotate) << note;
    EXPECT_EQ(ops[0].joint, "left_elbow") << note;
    EXPECT_EQ(ops[0].direction, "extend") << note;
  }
  const test::Clip kick = test::load_clip("kick", "cmu-daz/martial/04.bvh", 2.5, 3.8);
  for (const char* note : {"at full extension, freeze it a split second", "freeze for a split second at the top",
                           "hold it a split second at the top", "pause a split second at the top"}) {
    const auto ops = ops_of(kick, note, "a high right kick");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].kind, program::OpKind::kChangeSpeed) << note;
    EXPECT_EQ(ops[0].speed, "pause") << note;
  }
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// The takeoff said with its force ("push off harder", "spring off the floor stronger") is more of
// the jump it starts: the body higher, not a push forward.
TEST(NotesReader, AHarderTakeoffIsAHigherJump) {
  const test::Clip hop = test::load_clip("hop", "cmu-mb/131_03.bvh", 5.5, 8.0);
  for (const char* note : {"push off harder into the hop", "push off harder", "push off the floor harder",
                           "take off harder on the hop", "spring off the ground stronger"}) {
    const auto ops = ops_of(hop, note, "dancer does a small hop in place");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "waist") << note;
    EXPECT_EQ(ops[0].direction, "up") << note;
  }
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// A speed said of a made thing that is no prop of the body ("a slow dolly in", a camera's dolly:
// WordNet's first sense is an artifact) is that thing's speed, not the motion's: the note is
// refused when nothing else maps, and a movement the grammar knows keeps its speed ("a slow bow").
TEST(NotesReader, ASpeedOfAThingIsNotTheMotions) {
  const test::Clip walk = test::load_clip("walk", "bandai-eval/dataset-1_walk_happy_001.bvh", 0, 0);
  for (const char* note :
       {"make it more cinematic maybe a slow dolly in", "can we get a slow dolly-in on her face here",
        "add a slow dolly in", "a quick dolly out at the end"}) {
    llm::RuleTranslator rules;
    auto s = Session::from_canonical(walk.canonical, walk.body_height);
    ASSERT_TRUE(s.ok());
    auto t = rules.translate(TranslationRequest{note, "", &*s});
    ASSERT_TRUE(t.ok()) << note;
    EXPECT_EQ(t->kind, Translation::Kind::kNotUnderstood) << note << ": " << t->message;
  }
  const auto walk_slow = ops_of(walk, "make it a slow walk", "a person walks");
  ASSERT_EQ(walk_slow.size(), 1u);
  EXPECT_EQ(walk_slow[0].speed, "slow");
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// A limb or a reach sent to a place overhead ("fingertips to the sky", "reach for the ceiling") is
// the limb up; a gaze there stays the head's ("look to the sky").
TEST(NotesReader, ALimbSentOverheadGoesUp) {
  const test::Clip raise = test::load_clip("raise", "bandai-eval/dataset-2_raise-up-right-hand_normal_001.bvh", 0, 0);
  for (const char* note :
       {"fingertips to the sky", "hand to the ceiling", "the right hand to the sky", "arm towards the ceiling",
        "REACH! full stretch, fingertips to the sky", "stretch the arm towards the sky"}) {
    const auto ops = ops_of(raise, note, "someone raises their right hand");
    ASSERT_FALSE(ops.empty()) << note;
    EXPECT_TRUE(ops[0].joint == "right_hand" || ops[0].joint == "right_shoulder") << note << ": " << ops[0].joint;
    EXPECT_TRUE(ops[0].direction == "up" || ops[0].direction == "flex") << note << ": " << ops[0].direction;
  }
  const auto gaze = ops_of(raise, "look to the sky", "someone raises their right hand");
  ASSERT_EQ(gaze.size(), 1u);
  EXPECT_EQ(gaze[0].joint, "head");
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// A knee lowered is the thigh lowered (the hip extending), as a knee raised is the hip flexing; a
// negated verb with a direction of its own turns the direction, not the verb ("dont pull the knee
// up so high": the knee lower).
TEST(NotesReader, AKneeLoweredIsTheHipExtending) {
  const test::Clip kick = test::load_clip("kick", "bandai-eval/dataset-1_kick_normal_001.bvh", 5.0, 8.0);
  for (const char* note : {"lower the knee", "knee lower", "dont lift the knee so high",
                           "dont pull the knee up so high before the kick", "the knee should come down more"}) {
    const auto ops = ops_of(kick, note, "fighter chambers the knee and snaps a right kick");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "right_hip") << note;
    EXPECT_EQ(ops[0].direction, "extend") << note;
  }
  const auto bend = ops_of(kick, "bend the knee more", "fighter chambers the knee and snaps a right kick");
  ASSERT_FALSE(bend.empty());
  EXPECT_EQ(bend[0].joint, "right_knee");
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// "doesn't reach the head" names a target the part stays short of (higher at its highest); "not
// reach enough" is too little reach, more of the punch's own way.
TEST(NotesReader, TooLittleReachIsFurther) {
  const test::Clip punch = test::load_clip("punch", "bandai-eval/dataset-1_punch_normal_002.bvh", 1.0, 2.6);
  for (const char* note : {"the punch is not reach enough", "the punch does not reach far enough",
                           "the punch is not reach enough, make it go more far", "the jab doesnt reach enough"}) {
    const auto ops = ops_of(punch, note, "boxer dips and throws a right straight");
    ASSERT_FALSE(ops.empty()) << note;
    EXPECT_NE(ops[0].direction, "up") << note;
    EXPECT_TRUE(ops[0].direction == "forward" || ops[0].direction == "extend") << note << ": " << ops[0].direction;
  }
  const test::Clip raise = test::load_clip("raise", "bandai-eval/dataset-2_raise-up-right-hand_normal_001.bvh", 0, 0);
  const auto head = ops_of(raise, "the hand doesn't reach the head", "someone raises their right hand");
  ASSERT_FALSE(head.empty());
  EXPECT_EQ(head[0].direction, "up");
}

}  // namespace
}  // namespace meo

namespace meo {
namespace {

// Undo in other words (docs/NATURAL_LANGUAGE.md, "The notes reader", undo): a verb WordNet reads as
// discarding ("ditch", "throw away"), going back or starting again, with words that name no edit.
TEST(NotesReader, UndoInOtherWords) {
  const test::Clip bow = test::load_clip("bow", "bandai-eval/dataset-1_bow_normal_001.bvh", 0, 0);
  for (const char* note :
       {"throw that away and start again from the raw capture", "i liked the earlier take better, return to it",
        "ditch both of those edits", "revert to the untouched mocap", "the previous version was nicer, go back to it",
        "i liked the old one more, return to it"}) {
    const auto t = after_history(bow, {"bow deeper"}, note, "a man bows");
    EXPECT_EQ(t.kind, Translation::Kind::kRestore) << note;
  }
  // A note that names a change is no undo, whatever verb it uses.
  const auto lean = after_history(bow, {"bow deeper"}, "throw the arms out to the sides", "a man bows");
  EXPECT_EQ(lean.kind, Translation::Kind::kProgram);
}

// The wind-up's length is the speed before the action (notes_windup.hpp); "but" joins two changes.
TEST(NotesReader, WindUpLengthAndButJoinedChanges) {
  const test::Clip kick = test::load_clip("kick1", "bandai-eval/dataset-1_kick_normal_001.bvh", 9.8, 11.89);
  for (const char* note : {"shorten the windup", "the anticipation is too long", "less wind-up before the kick",
                           "make the windup shorter", "trim the wind up"}) {
    const auto ops = ops_of(kick, note, "a right kick from a guard");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].speed, "fast") << note;
    EXPECT_EQ(ops[0].time.fn, program::TimeFn::kBeforeJoint) << note;
  }
  const test::Clip punch = test::load_clip("lunge", "cmu-daz/martial/09.bvh", 10.3, 12.3);
  for (const char* note : {"give the punch more anticipation", "draw out the wind-up a bit"}) {
    const auto ops = ops_of(punch, note, "a lunge punch with the right hand");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].speed, "slow") << note;
  }
  // Its own time only: the change joined to it keeps the kick's moment.
  const auto two = ops_of(kick, "trim the wind up and kick higher", "a right kick from a guard");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1].time.fn, program::TimeFn::kWhenJoint);
  const test::Clip bow = test::load_clip("bow", "bandai-eval/dataset-1_bow_normal_001.bvh", 0, 0);
  for (const char* note : {"bow lower but rise back up faster", "go deeper on the bow but make it quicker"}) {
    const auto ops = ops_of(bow, note, "a man bows");
    ASSERT_EQ(ops.size(), 2u) << note;
    EXPECT_EQ(ops[0].joint, "waist") << note;
    EXPECT_EQ(ops[1].speed, "fast") << note;
  }
  EXPECT_EQ(ops_of(kick, "kick higher but slower", "a right kick from a guard").size(), 2u);
}

// A knee moved to a place is carried there by the hip (notes_carried.hpp); a knee that is a level is
// no part moved.
TEST(NotesReader, KneeCarriedByTheHip) {
  const test::Clip kick = test::load_clip("kick2", "bandai-eval/dataset-1_kick_normal_001.bvh", 5.0, 8.0);
  const char* ctx = "fighter chambers the knee and kicks with the right leg";
  for (const char* note : {"the knee shouldnt come up so high", "bring the knee down a bit on the kick",
                           "drop the knee lower after the kick", "keep the knee lower"}) {
    const auto ops = ops_of(kick, note, ctx);
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "right_hip") << note;
    EXPECT_EQ(ops[0].direction, "extend") << note;
  }
  const auto out = ops_of(kick, "knee out wider on the chamber", ctx);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].direction, "abduct");
  const auto bend = ops_of(kick, "bend the knee more", ctx);
  ASSERT_EQ(bend.size(), 1u);
  EXPECT_EQ(bend[0].joint, "right_knee");
  const test::Clip dribble = test::load_clip("dribble", "cmu-cc/006_02.bvh", 0, 0);
  const auto level = ops_of(dribble, "move the right hand down to knee height", "a player dribbles a basketball");
  ASSERT_EQ(level.size(), 1u);
  EXPECT_EQ(level[0].joint, "right_hand");
}

// More or less of a stoop (notes_stoop.hpp): the hunch concept's words with a degree bend or
// straighten the spine; a crouch keeps the grammar's own reading.
TEST(NotesReader, MoreOrLessOfAStoop) {
  const test::Clip old = test::load_clip("old", "bandai-eval/dataset-1_walk_old_001.bvh", 0, 0);
  const char* ctx = "an old man shuffles along";
  for (const char* note : {"less stooped please", "he is too stooped", "less hunched", "he slouches too much",
                           "she shouldnt slouch so much", "he shouldnt be hunched over that much"}) {
    const auto ops = ops_of(old, note, ctx);
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "waist") << note;
    EXPECT_EQ(ops[0].direction, "extend") << note;
  }
  for (const char* note : {"make him more slumped, he is exhausted", "more stooped", "hunch him over more"}) {
    const auto ops = ops_of(old, note, ctx);
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].direction, "flex") << note;
  }
  const auto crouch = ops_of(old, "more crouched", ctx);
  ASSERT_FALSE(crouch.empty());
  EXPECT_FALSE(crouch[0].joint == "waist" && crouch[0].direction == "flex");
}

// The writer's reasons ask nothing (notes_reasons.hpp): "more" in a reason is no amount, another
// person's sentence beside an order is dropped; "throws a kick" is a kick.
TEST(NotesReader, ReasonsAskNothing) {
  const test::Clip kick = test::load_clip("kick3", "bandai-eval/dataset-1_kick_normal_001.bvh", 1.0, 3.5);
  const char* ctx = "fighter throws a right front kick";
  for (const char* note :
       {"kick higher because the director wants more drama", "kick higher cuz the client wants way more energy",
        "kick higher, the director wants more"}) {
    const auto ops = ops_of(kick, note, ctx);
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "right_foot") << note;
    EXPECT_EQ(ops[0].direction, "up") << note;
    EXPECT_EQ(ops[0].amount, "normal") << note;
  }
  const auto lower = ops_of(kick, "kick lower, nobody kicks that high in a street fight", ctx);
  ASSERT_EQ(lower.size(), 1u);
  EXPECT_EQ(lower[0].direction, "down");
  const test::Clip punch = test::load_clip("punch2", "bandai-eval/dataset-1_punch_normal_002.bvh", 1.0, 2.6);
  const auto far = ops_of(punch, "punch further since the target is far away", "boxer throws a right straight");
  ASSERT_EQ(far.size(), 1u);
  EXPECT_EQ(far[0].amount, "normal");
  // The reason holds the change when nothing before it asks one: it stays.
  const test::Clip high = test::load_clip("martial7", "cmu-daz/martial/07.bvh", 0.2, 2.2);
  for (const char* note : {"too much on that kick. nobody goes that high in a real fight, bring it down a little",
                           "the kick is too high, bring it down a little"}) {
    const auto ops = ops_of(high, note, "martial artist throws a very high kick");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "right_foot") << note;
    EXPECT_EQ(ops[0].direction, "down") << note;
  }
}

// "the other hand ... instead" with no sided edit to switch is a change of its own, its "other" the
// hand the motion does not move; with nothing to change it still says there is no edit to switch.
TEST(NotesReader, OtherHandWithoutAnEarlierSide) {
  const test::Clip punch = test::load_clip("punch3", "bandai-eval/dataset-1_punch_normal_002.bvh", 1.0, 2.6);
  const char* ctx = "a right straight punch";
  for (const char* note : {"ok try bringing the other hand up to the chin instead", "no, raise the other hand instead",
                           "not that, lift the other hand up instead"}) {
    const auto t = after_history(punch, {"faster punch", "undo"}, note, ctx);
    ASSERT_EQ(t.kind, Translation::Kind::kProgram) << note;
    ASSERT_FALSE(t.program.ops.empty()) << note;
    EXPECT_EQ(t.program.ops[0].joint, "left_hand") << note;
  }
  const auto bare = after_history(punch, {"faster punch", "undo"}, "no, the other hand", ctx);
  EXPECT_EQ(bare.kind, Translation::Kind::kNotUnderstood);
}

// A fall to undo, the leg the body stands on, a locked joint (notes_balance.hpp), and a clause that
// only compares beside an order (notes_reasons.hpp).
TEST(NotesReader, FallsStandingLegAndLockedJoints) {
  const test::Clip back = test::load_clip("walkback", "bandai-eval/dataset-1_walk-back_normal_001.bvh", 0, 0);
  const char* ctx = "a person walks backwards";
  for (const char* note : {"he looks like he will fall over backwards", "looks like hes about to tip over backwards",
                           "she seems to be tumbling backward"}) {
    const auto ops = ops_of(back, note, ctx);
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "waist") << note;
    EXPECT_EQ(ops[0].direction, "flex") << note;
  }
  for (const char* note : {"he is toppling forward", "it feels like he keeps falling forwards"}) {
    const auto ops = ops_of(back, note, ctx);
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].direction, "extend") << note;
  }
  const test::Clip kick = test::load_clip("martial4", "cmu-daz/martial/04.bvh", 4.0, 6.0);
  const char* kctx = "martial artist throws a head-high kick";
  for (const char* note :
       {"bend the leg she is standing on", "soften the knee he stands on", "the leg he stands on is locked",
        "the leg he stand on is lock at top of kick, look like robot"}) {
    const auto ops = ops_of(kick, note, kctx);
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "right_knee") << note;  // the kick is the left leg's
    EXPECT_EQ(ops[0].direction, "flex") << note;
  }
  const auto order = ops_of(kick, "straighten the leg he stands on", kctx);  // an order keeps its way
  ASSERT_EQ(order.size(), 1u);
  EXPECT_EQ(order[0].joint, "right_knee");
  EXPECT_EQ(order[0].direction, "extend");
}

// Two changes where one clause's part is a word WordNet maps ("that chin") and a demonstrative before
// a degree ("that much") is no pronoun: each clause is read, none lost.
TEST(NotesReader, ClausesWithDemonstratives) {
  const test::Clip punch = test::load_clip("cross", "bandai-eval/dataset-1_punch_normal_002.bvh", 4.6, 6.0);
  for (const char* note : {"sit into the stance more and keep that chin down", "sink lower, and keep that chin down",
                           "get lower and keep that chin tucked"}) {
    const auto ops = ops_of(punch, note, "a right cross");
    ASSERT_EQ(ops.size(), 2u) << note;
    EXPECT_EQ(ops[0].joint, "waist") << note;
    EXPECT_EQ(ops[1].joint, "head") << note;
    EXPECT_EQ(ops[1].direction, "flex") << note;
  }
}

// A part before "level" or "height" says how high, it is no part to move (notes_levels.hpp).
TEST(NotesReader, APartsLevelIsHowHigh) {
  const test::Clip kick = test::load_clip("kick4", "bandai-eval/dataset-1_kick_normal_001.bvh", 5.5, 7.5);
  const char* ctx = "a fighter throws a right kick out of a boxing guard";
  for (const char* note :
       {"i want that foot up at head level", "way more height on the kick, i want that foot up at head level",
        "get the foot up to head level", "kick up to head height", "kick higher, foot at head height",
        "foot at shoulder height on the kick"}) {
    const auto ops = ops_of(kick, note, ctx);
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "right_foot") << note;
    EXPECT_EQ(ops[0].direction, "up") << note;
  }
}

// A tempo said with an adjective WordNet puts with agitation or haste, or with calm or slowness
// (notes_tempo.hpp): a state is undone, a wish is followed.
TEST(NotesReader, TempoAdjectives) {
  const test::Clip wave = test::load_clip("wave2", "bandai-eval/dataset-2_wave-right-hand_normal_001.bvh", 0, 0);
  const char* ctx = "a person waves hello with the right hand";
  for (const char* note : {"the waving looks frantic", "is waving too much strong, make more calm. not so frantic",
                           "the wave is hectic", "make the wave calmer", "the kicks feel frenzied"}) {
    const auto ops = ops_of(wave, note, ctx);
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].speed, "slow") << note;
  }
  for (const char* note : {"the walk looks sluggish", "it looks too calm"}) {
    const auto ops = ops_of(wave, note, ctx);
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].speed, "fast") << note;
  }
}

// A joint's movement said as a noun WordNet derives from extend or flex (notes_nominal.hpp); a word
// that is a verb too keeps its verb.
TEST(NotesReader, JointMovementAsANoun) {
  const test::Clip punch = test::load_clip("dip", "bandai-eval/dataset-1_punch_normal_002.bvh", 3.0, 4.5);
  const char* ctx = "boxer dips and throws a right";
  for (const char* note :
       {"full arm extension", "more extension in the arm", "full extension of the arm on the punch"}) {
    const auto ops = ops_of(punch, note, ctx);
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "right_elbow") << note;
    EXPECT_EQ(ops[0].direction, "extend") << note;
  }
  const auto knee = ops_of(punch, "more knee flexion on the punch", ctx);
  ASSERT_FALSE(knee.empty());
  EXPECT_EQ(knee[0].direction, "flex");
  const auto two = ops_of(punch, "bigger dip on the punch and full arm extension", ctx);
  EXPECT_EQ(two.size(), 2u);
  const test::Clip dance = test::load_clip("indian", "cmu-daz/indian/13.bvh", 0, 0);
  const auto out = ops_of(dance, "stretch the arms out to the sides", "a person does an indian dance");
  ASSERT_FALSE(out.empty());
  EXPECT_NE(out[0].joint, "left_elbow");
}

// A joint turned both ways at one time: the way said first stands; at two times both stay.
TEST(NotesReader, OppositeTurnsAtOneTime) {
  const test::Clip punch = test::load_clip("martial6", "cmu-daz/martial/06.bvh", 2.0, 8.0);
  const char* ctx = "a martial artist throws punches";
  for (const char* note : {"tuck that chin, eyes up through the brows", "chin down, eyes up"}) {
    const auto ops = ops_of(punch, note, ctx);
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].direction, "flex") << note;
  }
  const auto two = ops_of(punch, "look down at the start and look up at the end", ctx);
  EXPECT_EQ(two.size(), 2u);
}

// A thing the context says is held in both hands moves both hands ("a two-handed sword", "in both
// hands"); the context's movement said as a noun ("before the chop") is no body part.
TEST(NotesReader, AThingHeldInBothHandsMovesBoth) {
  const test::Clip& chop = test::load_clip("chop", "cmu-cc/002_07.bvh", 0.3, 2.3);
  for (const char* ctx : {"a person lifts a two-handed sword over the head and chops down",
                          "a person holds a sword in both hands and chops down"}) {
    for (const char* note : {"lift the sword higher", "raise the sword higher", "the blade should finish lower"}) {
      const auto ops = ops_of(chop, note, ctx);
      ASSERT_EQ(ops.size(), 2u) << note << " / " << ctx;
      EXPECT_EQ(ops[0].joint, "left_hand") << note;
      EXPECT_EQ(ops[1].joint, "right_hand") << note;
    }
  }
  const auto one = ops_of(chop, "lift the sword higher", "a person lifts a sword over the head and chops down");
  ASSERT_EQ(one.size(), 1u);
  for (const char* note : {"sword needs to go higher before the chop", "the hands higher before the chop"}) {
    const auto ops = ops_of(chop, note, "a person lifts a two-handed sword over the head and chops down");
    for (const auto& o : ops) EXPECT_NE(o.joint, "head") << note;
  }
}

// "waving hand is too low, raise it": a verb right before a body part in a clause that says "is"
// describes the part, and "it" in the next clause is that part.
TEST(NotesReader, AParticipleBeforeAPartSaysWhatItIs) {
  const test::Clip& wave = test::load_clip("wave_l", "bandai-eval/dataset-2_wave-left-hand_elderly_001.bvh", 0, 0);
  for (const char* note : {"waving hand is too low, raise it", "waving hand is too low, lift it",
                           "raised hand is too low, raise it higher", "waving arm is too low, raise it"}) {
    const auto ops = ops_of(wave, note, "an elderly woman waves");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint.substr(0, 5), "left_") << note;
    EXPECT_TRUE(ops[0].direction == "up" || ops[0].direction == "flex") << note << ": " << ops[0].direction;
  }
}

// "stand tall", "stand up tall": the upright posture (the back straightened), no raise of the hips.
TEST(NotesReader, StandTallIsTheUprightPosture) {
  const test::Clip& walk = test::load_clip("walk", "cmu-cc/002_01.bvh", 0, 0);
  for (const char* note :
       {"stand up tall", "stand tall", "stand up tall, chest proud", "walk tall", "stand tall, no slouching"}) {
    const auto ops = ops_of(walk, note, "a person walks");
    ASSERT_FALSE(ops.empty()) << note;
    for (const auto& o : ops) EXPECT_EQ(o.kind, program::OpKind::kRotate) << note;
  }
}

// "jump higher and farther": two places joined by "and" after one action's verb are two changes.
TEST(NotesReader, OneVerbWithTwoPlacesIsTwoChanges) {
  const test::Clip& jump = test::load_clip("jump_fw", "cmu-mb/01_01.bvh", 1.0, 3.0);
  for (const char* note :
       {"jump higher and farther", "jump farther and higher", "jump higher and further", "jmup higer and farhter"}) {
    const auto ops = ops_of(jump, note, "a person does a standing jump forward");
    ASSERT_EQ(ops.size(), 2u) << note;
    EXPECT_NE(ops[0].direction, ops[1].direction) << note;
  }
  const test::Clip& kick = test::load_clip("kick_fw", "cmu-daz/martial/03.bvh", 0.5, 2.5);
  EXPECT_EQ(ops_of(kick, "kick higher and farther", "a front kick with the right leg").size(), 2u);
}

// "the punches are too high" where the context has each side throw one: both hands, each at its own
// extreme; one punch said ("the punch") stays one hand.
TEST(NotesReader, PluralStrikesOfBothSidesAreBothLimbs) {
  const test::Clip& punch = test::load_clip("martial8", "cmu-daz/martial/08.bvh", 2.0, 6.0);
  for (const char* ctx :
       {"martial artist holds out a right then a left punch", "a boxer throws a left and a right punch"}) {
    for (const char* note :
         {"the punches are too high", "punches are too high", "lower the punches", "the punches need to be lower"}) {
      const auto ops = ops_of(punch, note, ctx);
      ASSERT_EQ(ops.size(), 2u) << note << " / " << ctx;
      for (const auto& o : ops) EXPECT_EQ(o.time.joint, o.joint) << note;
    }
  }
  EXPECT_EQ(ops_of(punch, "the punch is too high", "martial artist holds out a right then a left punch").size(), 1u);
}

// "a bigger step with the front foot": the limb said after an action by its place in it ("front",
// "lead", "stepping") is the limb the action already uses.
TEST(NotesReader, TheLimbOfAnActionByItsPlace) {
  const test::Clip& lunge = test::load_clip("lunge", "cmu-daz/martial/09.bvh", 7.0, 9.0);
  const auto plain = ops_of(lunge, "take a bigger step", "a lunge punch");
  ASSERT_EQ(plain.size(), 1u);
  for (const char* note :
       {"bigger step with the front foot", "a longer step with the lead leg", "bigger step with the stepping foot",
        "a bigger step with his front foot", "step further with the leading foot"}) {
    const auto ops = ops_of(lunge, note, "a lunge punch");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, plain[0].joint) << note;
    EXPECT_EQ(ops[0].direction, "forward") << note;
  }
}

// Two comparatives of place on one movement are two ways ("jump higher and further"), and a plus or
// an ampersand set apart by spaces joins two changes as "and" does ("ctrl+z" stays a key).
TEST(NotesReader, TwoWaysAndSignJoiners) {
  const test::Clip jump = test::load_clip("jump12", "cmu-cc/001_01.bvh", 1.2, 2.8);
  const test::Clip kick = test::load_clip("kick1", "bandai-eval/dataset-1_kick_normal_001.bvh", 1.0, 3.5);
  const test::Clip punch = test::load_clip("punch2", "bandai-eval/dataset-1_punch_normal_002.bvh", 0, 0);
  const std::pair<const test::Clip*, const char*> ways[] = {{&jump, "jump higher and further"},
                                                            {&jump, "jump farther and higher"},
                                                            {&jump, "jump higher and farther"},
                                                            {&kick, "kick higher and farther"},
                                                            {&punch, "punch further and higher"}};
  for (const auto& [clip, note] : ways) {
    const auto ops = ops_of(*clip, note, "a person moves");
    ASSERT_EQ(ops.size(), 2u) << note;
    EXPECT_EQ(ops[0].joint, ops[1].joint) << note;
    EXPECT_NE(ops[0].direction, ops[1].direction) << note;
  }
  const auto land = ops_of(jump, "higher jump + softer landing", "a person jumps forward");
  ASSERT_GE(land.size(), 2u);
  EXPECT_EQ(land[0].direction, "up");
  for (const char* note : {"higher kick + faster", "kick higher & faster", "higher kick +faster"}) {
    const auto ops = ops_of(kick, note, "a person kicks");
    ASSERT_EQ(ops.size(), 2u) << note;
    EXPECT_EQ(ops[1].kind, program::OpKind::kChangeSpeed) << note;
  }
  const test::Clip walk = test::load_clip("walk", "cmu-cc/002_01.bvh", 0, 0);
  const auto slower = ops_of(walk, "bend the knees more + slower", "a person walks");
  ASSERT_EQ(slower.size(), 3u);
  EXPECT_EQ(slower[2].speed, "slow");
  const auto undo = after_history(walk, {"raise the left hand"}, "ctrl+z", "a person walks");
  EXPECT_EQ(undo.kind, Translation::Kind::kRestore);
}

// A pause whose length is said in seconds gets the amount whose hold is nearest (0.5 s, 1 s, 2 s).
TEST(NotesReader, PauseLengthInSeconds) {
  const test::Clip salsa = test::load_clip("salsa20", "cmu-daz/salsa/20.bvh", 10.0, 13.98);
  const test::Clip jump = test::load_clip("jump12", "cmu-cc/001_01.bvh", 1.2, 2.8);
  const std::tuple<const test::Clip*, const char*, const char*> notes[] = {
      {&salsa, "hold the end pose for like 2 seconds", "a_lot"},
      {&salsa, "freeze at the end for three seconds", "a_lot"},
      {&salsa, "hold the final pose for a couple of seconds", "a_lot"},
      {&salsa, "freeze for 0.5 seconds at the end", "slightly"},
      {&jump, "pause for half a second at the top of the jump", "slightly"},
      {&jump, "hang in the air for 2 seconds", "a_lot"},
      {&salsa, "hold the last pose a second", "normal"}};
  for (const auto& [clip, note, amount] : notes) {
    const auto ops = ops_of(*clip, note, "a dancer");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].speed, "pause") << note;
    EXPECT_EQ(ops[0].amount, amount) << note;
  }
}

// "no, the other one" after a change timed by the motion's event ("on the kick"): the part switches
// side, the event's moment stays; a joint's own moment ("the right hand at its highest") switches with it.
TEST(NotesReader, SideCorrectionKeepsTheEventsMoment) {
  const test::Clip kick = test::load_clip("kick1", "bandai-eval/dataset-1_kick_normal_001.bvh", 1.0, 3.5);
  const char* ctx = "fighter throws a right kick from guard";
  for (const char* note : {"no, the other one. the standing leg", "wrong leg", "no, the other knee",
                           "the other leg, not that one", "no the other side"}) {
    const auto t = after_history(kick, {"bend the knee more on the kick"}, note, ctx);
    ASSERT_EQ(t.kind, Translation::Kind::kProgram) << note;
    ASSERT_EQ(t.program.ops.size(), 1u) << note;
    EXPECT_EQ(t.program.ops[0].joint, "left_knee") << note;
    EXPECT_EQ(t.program.ops[0].time.joint, "right_foot") << note;
  }
  const test::Clip walk = test::load_clip("walk", "cmu-cc/002_01.bvh", 0, 0);
  const auto hand = after_history(walk, {"raise the right hand higher"}, "no the other hand", "a person walks");
  ASSERT_EQ(hand.kind, Translation::Kind::kProgram);
  ASSERT_EQ(hand.program.ops.size(), 1u);
  EXPECT_EQ(hand.program.ops[0].joint, "left_hand");
  EXPECT_NE(hand.program.ops[0].time.joint, "right_hand");  // its own moment switched, or none
}

// "also point the toes" after "kick higher": a follow-up that orders a change of its own (a verb
// before its object) is that change, not the last edit repeated on the part it names.
TEST(NotesReader, AlsoWithAVerbIsAChangeOfItsOwn) {
  const test::Clip kick = test::load_clip("martial7", "cmu-daz/martial/07.bvh", 0.2, 2.0);
  for (const char* note : {"ok and now also point the toes", "point the toes too", "also point the toes",
                           "and point the foot as well", "now point the toes too please"}) {
    const auto t = after_history(kick, {"kick higher"}, note, "a high right kick");
    ASSERT_EQ(t.kind, Translation::Kind::kProgram) << note;
    ASSERT_EQ(t.program.ops.size(), 1u) << note;
    EXPECT_EQ(t.program.ops[0].kind, program::OpKind::kRotate) << note;
    EXPECT_EQ(t.program.ops[0].joint, "right_foot") << note;
    EXPECT_EQ(t.program.ops[0].direction, "extend") << note;
  }
  const test::Clip walk = test::load_clip("walk", "cmu-cc/002_01.bvh", 0, 0);
  const auto too = after_history(walk, {"lower your right hand"}, "do the left hand too", "a person walks");
  ASSERT_EQ(too.kind, Translation::Kind::kProgram);
  EXPECT_EQ(too.program.ops[0].joint, "left_hand");
}

// The waist is the spine's hinge: less bend there straightens the spine, more bends it, whatever
// the order of the degree and "at the waist".
TEST(NotesReader, BendAtTheWaistByDegree) {
  const test::Clip walk = test::load_clip("walk", "cmu-cc/002_01.bvh", 0, 0);
  const std::pair<const char*, const char*> notes[] = {
      {"bend less at the waist", "extend"},  {"less bend at the waist", "extend"},
      {"straighten at the waist", "extend"}, {"straighten the waist", "extend"},
      {"bend more at the waist", "flex"},    {"bend a bit more at the waist", "flex"},
      {"bend more at the hips", "flex"}};
  for (const auto& [note, way] : notes) {
    const auto ops = ops_of(walk, note, "a person walks");
    ASSERT_EQ(ops.size(), 1u) << note;
    EXPECT_EQ(ops[0].joint, "waist") << note;
    EXPECT_EQ(ops[0].direction, way) << note;
  }
}

// "zero knee bend", "more elbow bend": a hinge as the first noun of a compound names the kind of
// joint, so both of them; "the left knee bend" keeps its side.
TEST(NotesReader, HingeInACompoundIsBoth) {
  const test::Clip walk = test::load_clip("walk7", "cmu-cc/007_04.bvh", 0, 0);
  for (const char* note : {"zero knee bend", "barely any knee bend", "more knee bend",
                           "he looks stiff as a board, zero knee bend", "zero elbow bend", "a bit more elbow bend"}) {
    const auto ops = ops_of(walk, note, "a slow walk");
    ASSERT_EQ(ops.size(), 2u) << note;
    EXPECT_NE(ops[0].joint, ops[1].joint) << note;
    EXPECT_EQ(ops[0].direction, "flex") << note;
  }
  const auto left = ops_of(walk, "more left knee bend", "a slow walk");
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left[0].joint, "left_knee");
}

// "chop lower and faster": a clause of a movement's verb and a comparative that the grammar alone
// refuses gets the later stages' reading beside the speed; a lone comparative split from a clause
// ("drop the left hand a little lower") is no clause of its own.
TEST(NotesReader, MovementVerbWithAComparativeBesideASpeed) {
  const test::Clip chop = test::load_clip("chop", "cmu-cc/002_07.bvh", 2.3, 4.3);
  const char* ctx = "a person chops down with a two-handed sword";
  for (const char* note :
       {"chop lower and faster", "chop lower, and faster", "swing lower and faster", "slash lower and slower"}) {
    const auto ops = ops_of(chop, note, ctx);
    ASSERT_EQ(ops.size(), 2u) << note;
    EXPECT_EQ(ops[0].direction, "down") << note;
    EXPECT_EQ(ops[1].kind, program::OpKind::kChangeSpeed) << note;
  }
  const test::Clip both = test::load_clip("raise2", "bandai-eval/dataset-2_raise-up-both-hands_normal_001.bvh", 0, 0);
  const auto one = ops_of(both, "drop the left hand a little lower", "a person raises both hands");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].joint, "left_hand");
}

}  // namespace
}  // namespace meo
