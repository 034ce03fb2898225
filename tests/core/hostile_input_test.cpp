// Hostile inputs (issue 17's red-team table), each generated here in code (no large files in git):
// tiny inputs that ask for huge allocations, absurd numbers and frame rates, deep skeleton chains, and
// a session that keeps motions without bound. Each must end in a clear status that names the limit
// (docs/LIMITS.md), never in an allocation, a crash, a stack overflow or a non-finite output.
#include <gtest/gtest.h>
#include <pthread.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>

#include "clips.hpp"
#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/bvh/bvh_writer.hpp"
#include "meo/core/engine/engine.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/limits.hpp"
#include "meo/core/program/parser.hpp"
#include "meo/core/program/program_json.hpp"
#include "meo/core/resample.hpp"
#include "meo/core/session/session.hpp"

namespace meo {
namespace {

// A program that flexes the right knee of motion_LOAD at FRAME and saves motion_SAVE.
std::string knee_edit(int load, int save, int frame) {
  return "def edit():\n    load_motion(\"motion_" + std::to_string(load) +
         "\")\n    do_rotate(\"right_knee\", \"flex\", at_frame(" + std::to_string(frame) +
         "))\n    save_motion(\"motion_" + std::to_string(save) + "\")\n";
}

// Every test starts and ends with the default limits.
class Hostile : public ::testing::Test {
 protected:
  void SetUp() override { reset_limits(); }
  void TearDown() override { reset_limits(); }
};

void expect_status(const Status& s, StatusCode code, std::initializer_list<const char*> fragments) {
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(static_cast<int>(s.code()), static_cast<int>(code)) << s.message();
  for (const char* f : fragments) {
    EXPECT_NE(s.message().find(f), std::string::npos) << "message: " << s.message() << "\nmissing: " << f;
  }
}

// A limit refusal names the limit, says how to raise it and points at the docs.
void expect_limit(const Status& s, StatusCode code, const std::string& limit) {
  expect_status(s, code, {limit.c_str(), "meo_limit_set", "docs/LIMITS.md"});
}

// Peak resident memory of this process so far, in MiB (Linux reports KiB).
double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// A chain ROOT j0 { JOINT j1 { ... End Site } } of `depth` joints, `channels` per joint (0 or 3
// rotations, the root 6), with `frames` declared and `frame_lines` lines of zeros written.
std::string chain_bvh(int depth, int channels, const std::string& frames, int frame_lines,
                      const std::string& frame_time = "0.0333333") {
  std::string s = "HIERARCHY\n";
  int values = 0;
  for (int d = 0; d < depth; ++d) {
    s += d == 0 ? "ROOT j0\n{\nOFFSET 0 0 0\n" : "JOINT j" + std::to_string(d) + "\n{\nOFFSET 0 1 0\n";
    if (channels == 0) {
      s += "CHANNELS 0\n";
    } else if (d == 0) {
      s += "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
      values += 6;
    } else {
      s += "CHANNELS 3 Zrotation Xrotation Yrotation\n";
      values += 3;
    }
  }
  s += "End Site\n{\nOFFSET 0 1 0\n}\n";
  for (int d = 0; d < depth; ++d) s += "}\n";
  s += "MOTION\nFrames: " + frames + "\nFrame Time: " + frame_time + "\n";
  std::string line;
  for (int k = 0; k < values; ++k) line += k ? " 0" : "0";
  for (int f = 0; f < frame_lines; ++f) s += line + "\n";
  return s;
}

// `joints` siblings under one root, one channel each.
std::string wide_bvh(int joints, const std::string& frames) {
  std::string s = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 1 Xposition\n";
  for (int j = 1; j < joints; ++j) s += "JOINT j" + std::to_string(j) + "\n{\nOFFSET 0 1 0\nCHANNELS 1 Zrotation\n}\n";
  s += "}\nMOTION\nFrames: " + frames + "\nFrame Time: 0.0333333\n";
  return s;
}

BvhReadOptions metres() {
  BvhReadOptions o;
  o.unit_scale = 1.0;
  return o;
}

// ---- Memory bombs: tiny inputs, huge declared sizes. Refused before allocating. ----

TEST_F(Hostile, ProgramOfSixtyFourSlowDownsIsRefusedBeforeItsMotionIsAllocated) {
  // 5 KB of Python: each line makes the whole motion 3x longer (3^64 frames in all).
  std::string text = "def edit():\n    load_motion(\"motion_0\")\n";
  for (int i = 0; i < 64; ++i) {
    text += "    do_change_speed(\"slow\", at_global_moment(\"entire_motion\"), amount=\"a_lot\")\n";
  }
  text += "    save_motion(\"motion_1\")\n";
  EXPECT_LT(text.size(), 6000u);
  // A short clip and a frames limit 50x below the default keep the test fast under ASan; the default
  // (1,000,000) is measured through the CLI in docs/LIMITS.md.
  ASSERT_TRUE(set_limit("frames", 20'000).ok());
  test::Clip c = test::load_clip("walk 1 s", "cmu-cc/002_01.bvh", 0.0, 1.0);
  auto session = Session::from_canonical(c.canonical, c.body_height);
  ASSERT_TRUE(session.ok()) << session.status().message();
  auto r = session->run(text);
  expect_limit(r.status(), StatusCode::kOutOfRange, "frames limit of 20000");
  expect_status(r.status(), StatusCode::kOutOfRange, {"do_change_speed", "retimed motion"});
  EXPECT_EQ(session->motion_count(), 1);  // nothing kept
  EXPECT_LT(peak_rss_mib(), 2000.0);
}

TEST_F(Hostile, ChannelsZeroWithTenMillionFramesIsRefusedByItsJointCount) {
  // 100 joints, no channels at all, 10^7 frames declared: about 3.8 KB.
  const std::string text = chain_bvh(100, 0, "10000000", 0);
  EXPECT_LT(text.size(), 5000u);
  auto m = read_bvh_string(text, metres(), "zero.bvh");
  expect_limit(m.status(), StatusCode::kParseError, "frames limit of 1000000");
  expect_status(m.status(), StatusCode::kParseError, {"zero.bvh:"});
  // Past the frames limit it is the frames x joints product that refuses it.
  ASSERT_TRUE(set_limit("frames", 1e8).ok());
  m = read_bvh_string(text, metres(), "zero.bvh");
  expect_limit(m.status(), StatusCode::kParseError, "frame_joints limit of 50000000");
  // And within every limit, a file without the frame lines is too short.
  ASSERT_TRUE(set_limit("frame_joints", 2e9).ok());
  m = read_bvh_string(text, metres(), "zero.bvh");
  expect_status(m.status(), StatusCode::kParseError, {"too short"});
}

TEST_F(Hostile, FiveThousandJointsTimesTwentyThousandFramesIsRefused) {
  const std::string text = wide_bvh(5000, "20000");
  auto m = read_bvh_string(text, metres(), "wide.bvh");
  expect_limit(m.status(), StatusCode::kParseError, "joints limit of 1000");
  ASSERT_TRUE(set_limit("joints", 10'000).ok());
  m = read_bvh_string(text, metres(), "wide.bvh");
  expect_limit(m.status(), StatusCode::kParseError, "frame_joints limit");
  expect_status(m.status(), StatusCode::kParseError, {"20000 x 5000"});
}

TEST_F(Hostile, TooManyChannelsIsRefused) {
  ASSERT_TRUE(set_limit("channels", 10).ok());
  auto m = read_bvh_string(chain_bvh(4, 3, "1", 1), metres(), "c.bvh");
  expect_limit(m.status(), StatusCode::kParseError, "channels limit of 10");
}

TEST_F(Hostile, ProgramTextAndJsonPastOneMebibyteAreRefusedAtTheParser) {
  const std::string python = "def edit():\n    load_motion(\"motion_0\")\n#" + std::string(1 << 20, 'x') + "\n";
  auto p = program::parse_program(python);
  expect_limit(p.status(), StatusCode::kParseError, "program_bytes limit of 1048576");
  const std::string json = "{\"format\":\"meo-program\",\"pad\":\"" + std::string(1 << 20, 'x') + "\"}";
  p = program::program_from_json(json);
  expect_limit(p.status(), StatusCode::kParseError, "program_bytes limit of 1048576");
  p = program::parse_any(json);
  expect_limit(p.status(), StatusCode::kParseError, "program_bytes");
  // The limit is the process-wide one: lowered, a short program is refused too.
  ASSERT_TRUE(set_limit("program_bytes", 16).ok());
  p = program::parse_program("def edit():\n    pass\n");
  expect_limit(p.status(), StatusCode::kParseError, "program_bytes limit of 16");
}

TEST_F(Hostile, BvhOutputPastItsLimitIsRefusedAndNoFileIsWritten) {
  auto m = read_bvh_string(chain_bvh(10, 3, "200", 200), metres(), "ten.bvh");
  ASSERT_TRUE(m.ok()) << m.status().message();
  ASSERT_TRUE(set_limit("bvh_output_bytes", 2000).ok());
  auto text = write_bvh_text(*m);
  expect_limit(text.status(), StatusCode::kOutOfRange, "bvh_output_bytes limit of 2000");
  EXPECT_EQ(write_bvh_string(*m), "");
  const std::string path = ::testing::TempDir() + "/hostile_out.bvh";
  std::remove(path.c_str());
  expect_limit(write_bvh_file(*m, path), StatusCode::kOutOfRange, "bvh_output_bytes");
  EXPECT_FALSE(std::ifstream(path).good());
  reset_limits();
  EXPECT_TRUE(write_bvh_text(*m).ok());
}

// ---- Absurd numbers and rates. ----

TEST_F(Hostile, RotationOfTenToThe308IsRefusedNotTurnedIntoNaNFrames) {
  std::string text = chain_bvh(3, 3, "171", 171);
  // Frame 5, value 5 (a rotation of the root).
  size_t pos = text.find("Frame Time:");
  for (int line = 0; line < 6; ++line) pos = text.find('\n', pos) + 1;
  text.replace(pos, 9, "0 0 0 0 1e308");
  auto m = read_bvh_string(text, metres(), "big.bvh");
  expect_limit(m.status(), StatusCode::kParseError, "bvh_value limit");
  expect_status(m.status(), StatusCode::kParseError, {"big.bvh:", "frame 5, value 5", "1e308"});
  // An OFFSET too.
  std::string off = chain_bvh(3, 3, "1", 1);
  off.replace(off.find("OFFSET 0 1 0"), 12, "OFFSET 0 1e300 0");
  expect_limit(read_bvh_string(off, metres(), "o.bvh").status(), StatusCode::kParseError, "bvh_value limit");
}

TEST_F(Hostile, FrameRatesOutsideOneToTenThousandAreRefused) {
  auto m = read_bvh_string(chain_bvh(3, 3, "2", 2, "1e-300"), metres(), "fast.bvh");
  expect_limit(m.status(), StatusCode::kParseError, "max_fps limit of 10000");
  m = read_bvh_string(chain_bvh(3, 3, "2", 2, "30"), metres(), "slow.bvh");
  expect_limit(m.status(), StatusCode::kParseError, "min_fps limit of 1");
  BvhReadOptions o = metres();
  o.fps_override = 1e6;
  m = read_bvh_string(chain_bvh(3, 3, "2", 2), o, "override.bvh");
  expect_limit(m.status(), StatusCode::kParseError, "max_fps");
  expect_status(m.status(), StatusCode::kParseError, {"override"});
  o.fps_override = 0.5;
  expect_limit(read_bvh_string(chain_bvh(3, 3, "2", 2), o, "o.bvh").status(), StatusCode::kParseError, "min_fps");
  // The edge rates themselves load.
  EXPECT_TRUE(read_bvh_string(chain_bvh(3, 3, "2", 2, "0.0001"), metres(), "e.bvh").ok());
  EXPECT_TRUE(read_bvh_string(chain_bvh(3, 3, "2", 2, "1"), metres(), "e.bvh").ok());
}

TEST_F(Hostile, ResamplerRefusesRatesOutsideTheLimits) {
  auto m = read_bvh_string(chain_bvh(3, 3, "30", 30), metres(), "r.bvh");
  ASSERT_TRUE(m.ok());
  expect_limit(resample(*m, 1e-300).status(), StatusCode::kOutOfRange, "min_fps limit of 1");
  expect_limit(resample(*m, 1e5).status(), StatusCode::kOutOfRange, "max_fps limit of 10000");
  // Within the rate limits, the resampled size is checked before it is allocated.
  ASSERT_TRUE(set_limit("frames", 100).ok());
  expect_limit(resample(*m, 10000).status(), StatusCode::kOutOfRange, "frames limit of 100");
}

TEST_F(Hostile, UnitScaleOfTenToThe300IsRefusedForReadingAndWriting) {
  const std::string text = chain_bvh(3, 3, "2", 2);
  BvhReadOptions o;
  o.unit_scale = 1e300;
  expect_limit(read_bvh_string(text, o, "u.bvh").status(), StatusCode::kOutOfRange, "max_unit_scale limit of 1000000");
  o.unit_scale = 1e-300;
  expect_limit(read_bvh_string(text, o, "u.bvh").status(), StatusCode::kOutOfRange, "min_unit_scale");
  auto m = read_bvh_string(text, metres(), "u.bvh");
  ASSERT_TRUE(m.ok());
  BvhWriteOptions w;
  w.unit_scale = 1e300;
  expect_limit(write_bvh_text(*m, w).status(), StatusCode::kOutOfRange, "max_unit_scale");
  const std::string path = ::testing::TempDir() + "/hostile_units.bvh";
  std::remove(path.c_str());
  EXPECT_FALSE(write_bvh_file(*m, path, w).ok());
  EXPECT_FALSE(std::ifstream(path).good());
  EXPECT_EQ(parse_unit_scale("1e300"), 1e300);  // parsing a number is not the place that bounds it
}

TEST_F(Hostile, WriterRefusesNonFiniteValuesAndWritesNoFile) {
  auto m = read_bvh_string(chain_bvh(3, 3, "4", 4), metres(), "n.bvh");
  ASSERT_TRUE(m.ok());
  m->rotation(2, 1) = Quat(std::nan(""), 0, 0, 0);
  auto text = write_bvh_text(*m);
  expect_status(text.status(), StatusCode::kInvalidArgument, {"frame 2", "joint 'j1'", "not finite"});
  const std::string path = ::testing::TempDir() + "/hostile_nan.bvh";
  std::remove(path.c_str());
  EXPECT_FALSE(write_bvh_file(*m, path).ok());
  EXPECT_FALSE(std::ifstream(path).good());
  m->rotation(2, 1) = Quat::Identity();
  m->set_root_translation(3, Vec3(0, HUGE_VAL, 0));
  expect_status(write_bvh_text(*m).status(), StatusCode::kInvalidArgument, {"frame 3", "Yposition", "not finite"});
}

TEST_F(Hostile, EngineRefusesAbsurdRatesAndWindowsInsteadOfOverflowingInt) {
  test::Clip c = test::load_clip("walk 1 s", "cmu-cc/002_01.bvh", 0.0, 1.0);
  auto p = program::parse_program(
      "def edit():\n    load_motion(\"motion_0\")\n"
      "    do_rotate(\"right_knee\", \"flex\", at_frame(20))\n    save_motion(\"motion_1\")\n");
  ASSERT_TRUE(p.ok()) << p.status().message();
  Motion fast = c.canonical;
  fast.set_fps(1e300);  // (window + 0.75) * fps overflowed int here
  EditInput in;
  in.loaded = &fast;
  in.body_height = c.body_height;
  expect_limit(run_program(*p, in).status(), StatusCode::kOutOfRange, "max_fps");
  in.loaded = &c.canonical;
  EngineOptions o;
  o.window_seconds = 1e300;
  expect_status(run_program(*p, in, o).status(), StatusCode::kInvalidArgument, {"window_seconds"});
  o.window_seconds = std::nan("");
  expect_status(run_program(*p, in, o).status(), StatusCode::kInvalidArgument, {"window_seconds"});
  // One rule for the engine, the C ABI and the CLI: (0, kMaxWindowSeconds] (engine.hpp).
  for (double w : {0.0, -0.5, kMaxWindowSeconds + 0.5}) {
    o.window_seconds = w;
    expect_status(run_program(*p, in, o).status(), StatusCode::kInvalidArgument, {"window_seconds", "(0, 10]"});
  }
  o.window_seconds = kMaxWindowSeconds;
  EXPECT_TRUE(run_program(*p, in, o).ok());
  // The same edit at sane values runs, and its output is finite.
  auto r = run_program(*p, in);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(write_bvh_text(r->motion).ok());
}

// ---- Deep chains: no recursion, linear time, at a 1 MB stack. ----

// Runs `body` on a thread with a 1 MiB stack (std::thread cannot set one).
void on_small_stack(const std::function<void()>& body) {
  pthread_attr_t attr;
  ASSERT_EQ(pthread_attr_init(&attr), 0);
  ASSERT_EQ(pthread_attr_setstacksize(&attr, 1 << 20), 0);
  pthread_t thread;
  auto run = [](void* arg) -> void* {
    (*static_cast<const std::function<void()>*>(arg))();
    return nullptr;
  };
  ASSERT_EQ(pthread_create(&thread, &attr, run, const_cast<std::function<void()>*>(&body)), 0);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
}

TEST_F(Hostile, ThreeThousandDeepChainIsRefusedByTheJointLimitAndParsesWhenRaised) {
  const std::string text = chain_bvh(3000, 3, "1", 1);
  auto m = read_bvh_string(text, metres(), "deep.bvh");
  expect_limit(m.status(), StatusCode::kParseError, "joints limit of 1000");
  ASSERT_TRUE(set_limit("joints", 4000).ok());
  ASSERT_TRUE(set_limit("channels", 10'000).ok());
  on_small_stack([&] {
    auto d = read_bvh_string(text, metres(), "deep.bvh");
    ASSERT_TRUE(d.ok()) << d.status().message();
    EXPECT_EQ(d->joint_count(), 3001);
  });
}

TEST_F(Hostile, HundredThousandDeepChainParsesWritesAndRunsFkOnAOneMebibyteStack) {
  constexpr int kDepth = 100'000;
  ASSERT_TRUE(set_limit("joints", 200'000).ok());
  ASSERT_TRUE(set_limit("channels", 400'000).ok());
  const std::string text = chain_bvh(kDepth, 3, "1", 1);
  on_small_stack([&] {
    auto m = read_bvh_string(text, metres(), "deep.bvh");
    ASSERT_TRUE(m.ok()) << m.status().message();
    ASSERT_EQ(m->joint_count(), kDepth + 1);
    WorldPose pose;
    compute_world_pose(*m, 0, &pose);
    EXPECT_DOUBLE_EQ(pose.positions.back().y(), kDepth);  // kDepth bones of 1 m, straight up
    auto out = write_bvh_text(*m);
    ASSERT_TRUE(out.ok()) << out.status().message();
    // Indentation stops growing at depth 32: the text stays linear in the joints (about 400 bytes each;
    // two spaces per level, as before, would make it 50 GB).
    EXPECT_LT(out->size(), static_cast<size_t>(kDepth) * 500);
    auto back = read_bvh_string(*out, metres(), "deep-out.bvh");
    ASSERT_TRUE(back.ok()) << back.status().message();
    EXPECT_EQ(back->joint_count(), kDepth + 1);
    EXPECT_TRUE(back->skeleton().same_topology(m->skeleton()));
    // Unit detection walks the tree too.
    EXPECT_GT(detect_unit_scale(m->skeleton()), 0.0);
  });
}

// ---- A session that keeps motions without bound. ----

TEST_F(Hostile, SessionMemoryBudgetRefusesTheEditThatCannotFit) {
  test::Clip c = test::load_clip("walk 2 s", "cmu-cc/002_01.bvh", 0.0, 2.0);
  auto s = Session::from_canonical(c.canonical, c.body_height);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->memory_budget(), int64_t{256} << 20);  // the session_bytes default
  ASSERT_TRUE(s->run(knee_edit(0, 1, 30)).ok());
  const int64_t two = s->kept_bytes();
  EXPECT_GT(two, static_cast<int64_t>(c.canonical.frame_count()) * 8);  // at least the time map
  // A budget just above what it keeps: an edit of motion_1 cannot fit, since motion_0, motion_1 (what it
  // loads) and the result are never dropped.
  s->set_memory_budget(two + 100);
  auto r = s->run(knee_edit(1, 2, 60));
  expect_status(r.status(), StatusCode::kOutOfRange,
                {"session: keeping motion_2", "every other motion dropped", "memory budget of", "set_memory_budget",
                 "session_bytes", "unchanged"});
  EXPECT_EQ(s->motion_count(), 2);
  EXPECT_EQ(s->kept_bytes(), two);
  EXPECT_EQ(s->dropped_count(), 0);
  // Through the process-wide limit (the C ABI's meo_limit_set("session_bytes", ...)); 0 removes it.
  s->set_memory_budget(-1);
  ASSERT_TRUE(set_limit("session_bytes", static_cast<double>(two + 100)).ok());
  EXPECT_FALSE(s->run(knee_edit(1, 2, 60)).ok());
  ASSERT_TRUE(set_limit("session_bytes", 0).ok());
  ASSERT_TRUE(s->run(knee_edit(1, 2, 60)).ok());
  EXPECT_EQ(s->motion_count(), 3);
  EXPECT_GT(s->kept_bytes(), two);
  // A restored copy shares its frames: it costs its time map, not another motion.
  const int64_t before = s->kept_bytes();
  ASSERT_TRUE(s->restore(0).ok());
  EXPECT_LT(s->kept_bytes() - before, static_cast<int64_t>(c.canonical.storage_bytes()) / 2);
}

TEST_F(Hostile, SessionMemoryBudgetDropsTheOldestMotionsFirst) {
  test::Clip c = test::load_clip("walk 2 s", "cmu-cc/002_01.bvh", 0.0, 2.0);
  auto s = Session::from_canonical(c.canonical, c.body_height);
  ASSERT_TRUE(s.ok());
  ASSERT_TRUE(s->run(knee_edit(0, 1, 30)).ok());
  const int64_t two = s->kept_bytes();
  ASSERT_TRUE(s->run(knee_edit(0, 2, 60)).ok());
  const int64_t three = s->kept_bytes();
  const int64_t one_edit = three - two;
  // Room for motion_0 and about two edits: each further edit of motion_0 drops the oldest edit.
  s->set_memory_budget(three + one_edit / 2);
  for (int i = 3; i <= 6; ++i) {
    auto r = s->run(knee_edit(0, i, 10 + 10 * i));
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_LE(s->kept_bytes(), s->memory_budget());
    const std::string dropped = "motion_" + std::to_string(i - 2);
    ASSERT_FALSE(r->warnings.empty());
    EXPECT_NE(r->warnings.back().find("the frames of " + dropped + " were dropped"), std::string::npos)
        << r->warnings.back();
    EXPECT_TRUE(s->dropped(i - 2));
    EXPECT_FALSE(s->dropped(i - 1));
    EXPECT_FALSE(s->dropped(i));
  }
  EXPECT_EQ(s->motion_count(), 7);
  EXPECT_EQ(s->dropped_count(), 4);
  EXPECT_FALSE(s->dropped(0));
  // A dropped motion keeps its record but cannot be loaded, shown, restored or undone to.
  EXPECT_EQ(s->motion(1).frame_count(), 0);
  EXPECT_FALSE(s->entry(1).program.empty());
  ASSERT_TRUE(s->entry(1).report.has_value());
  expect_status(s->run(knee_edit(1, 7, 30)).status(), StatusCode::kOutOfRange,
                {"load_motion(\"motion_1\")", "dropped", "memory budget", "session_bytes"});
  expect_status(s->motion_on_source_rig(2).status(), StatusCode::kOutOfRange, {"motion_2", "dropped"});
  expect_status(s->restore(3).status(), StatusCode::kOutOfRange, {"motion_3", "dropped"});
  expect_status(s->check_kept(4, "write"), StatusCode::kOutOfRange, {"write: motion_4", "dropped"});
  EXPECT_TRUE(s->check_kept(5, "write").ok());
  EXPECT_EQ(s->motion_count(), 7);  // the refusals changed nothing
  // Undo from motion_6 goes back to motion_0, which is never dropped.
  auto u = s->undo();
  ASSERT_TRUE(u.ok()) << u.status().message();
  EXPECT_EQ(u->load, "motion_0");
  EXPECT_LE(s->kept_bytes(), s->memory_budget());
}

// ---- The limits themselves. ----

TEST_F(Hostile, LimitsAreValidatedAndListed) {
  expect_status(set_limit("franes", 5), StatusCode::kInvalidArgument, {"unknown limit 'franes'", "frames"});
  expect_status(set_limit("frames", -1), StatusCode::kInvalidArgument, {"frames", "positive"});
  expect_status(set_limit("frames", 0), StatusCode::kInvalidArgument, {"positive"});
  expect_status(set_limit("frames", 1.5), StatusCode::kInvalidArgument, {"whole"});
  expect_status(set_limit("frames", 1e10), StatusCode::kInvalidArgument, {"at most 2147483647"});
  expect_status(set_limit("bvh_value", std::nan("")), StatusCode::kInvalidArgument, {"finite"});
  expect_status(set_limit("min_fps", 20000), StatusCode::kInvalidArgument, {"min_fps", "max_fps"});
  EXPECT_EQ(*get_limit("frames"), 1'000'000);
  EXPECT_EQ(*get_limit("min_fps"), 1.0);
  EXPECT_FALSE(get_limit("nope").ok());
  EXPECT_EQ(limit_names().size(), 15u);
  for (const std::string& n : limit_names()) EXPECT_TRUE(get_limit(n).ok()) << n;
  ASSERT_TRUE(set_limit("frames", 5).ok());
  EXPECT_EQ(limits().frames, 5);
  Limits bad;
  bad.max_unit_scale = 0;
  EXPECT_FALSE(set_limits(bad).ok());
  EXPECT_EQ(limits().frames, 5);  // unchanged
}

// Run by ctest as hostile_input_env with MEO_LIMITS="frames=1234,bogus=7,joints=x" (tests/CMakeLists.txt):
// the good entry applies, the bad ones are skipped.
TEST(HostileEnv, LimitsComeFromTheEnvironment) {
  const char* env = std::getenv("MEO_LIMITS");
  if (!env) GTEST_SKIP() << "MEO_LIMITS is not set (ctest's hostile_input_env sets it)";
  EXPECT_EQ(limits().frames, 1234);
  EXPECT_EQ(limits().joints, Limits().joints);
  auto m = read_bvh_string(chain_bvh(3, 3, "2000", 0), metres(), "env.bvh");
  expect_limit(m.status(), StatusCode::kParseError, "frames limit of 1234");
}

}  // namespace
}  // namespace meo
