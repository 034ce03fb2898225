// BVH reader: every malformed kind gets a clear error naming the line; valid variants load.
#include "meo/core/bvh/bvh_reader.hpp"

#include <gtest/gtest.h>

#include "meo/core/fk.hpp"

namespace meo {
namespace {

const char* kHeader =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT Spine\n"
    "  {\n"
    "    OFFSET 0 10 0\n"
    "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 5 0\n"
    "    }\n"
    "  }\n"
    "}\n";

std::string with_motion(const std::string& motion) { return std::string(kHeader) + motion; }

const std::string kGoodMotion = "MOTION\nFrames: 2\nFrame Time: 0.05\n0 90 0 0 0 0 0 0 0\n1 90 0 0 0 0 90 0 0\n";

// Parses `text` and expects a parse error whose message contains every fragment.
void expect_error(const std::string& text, std::initializer_list<const char*> fragments,
                  StatusCode code = StatusCode::kParseError) {
  BvhReadOptions o;
  o.unit_scale = 0.01;
  auto m = read_bvh_string(text, o, "test.bvh");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.status().code(), code);
  for (const char* f : fragments) {
    EXPECT_NE(m.status().message().find(f), std::string::npos)
        << "message: " << m.status().message() << "\nmissing: " << f;
  }
}

TEST(BvhReader, EmptyText) { expect_error("", {"test.bvh:1", "HIERARCHY"}); }

TEST(BvhReader, MissingHierarchyKeyword) { expect_error("ROOT Hips\n{\n", {"test.bvh:1", "HIERARCHY"}); }

TEST(BvhReader, MissingMotionSection) { expect_error(kHeader, {"missing MOTION"}); }

TEST(BvhReader, TruncatedFrames) {
  expect_error(with_motion("MOTION\nFrames: 3\nFrame Time: 0.05\n0 90 0 0 0 0 0 0 0\n1 90 0 0 0 0 0 0 0\n"),
               {"truncated"});
}

TEST(BvhReader, TruncatedHierarchy) {
  expect_error("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition",
               {"test.bvh:5", "not a channel name"});
}

TEST(BvhReader, TooFewValuesOnAFrameLine) {
  expect_error(with_motion("MOTION\nFrames: 2\nFrame Time: 0.05\n0 90 0 0 0 0 0 0 0\n1 90 0 0 0 0 0 0\n"),
               {"test.bvh:20", "frame 1 has 8 values", "need 9"});
}

TEST(BvhReader, TooManyValuesOnAFrameLine) {
  expect_error(with_motion("MOTION\nFrames: 1\nFrame Time: 0.05\n0 90 0 0 0 0 0 0 0 7\n"),
               {"test.bvh:19", "more than the 9 values"});
}

TEST(BvhReader, NotANumber) {
  expect_error(with_motion("MOTION\nFrames: 1\nFrame Time: 0.05\n0 90 0 0 abc 0 0 0 0\n"),
               {"test.bvh:19", "value 5", "'abc' is not a number"});
}

TEST(BvhReader, NanValue) {
  expect_error(with_motion("MOTION\nFrames: 1\nFrame Time: 0.05\n0 90 0 nan 0 0 0 0 0\n"),
               {"test.bvh:19", "not finite"});
}

TEST(BvhReader, InfValue) {
  expect_error(with_motion("MOTION\nFrames: 1\nFrame Time: 0.05\n0 90 0 0 0 0 inf 0 0\n"),
               {"test.bvh:19", "not finite"});
}

TEST(BvhReader, NanOffset) {
  std::string text = with_motion(kGoodMotion);
  text.replace(text.find("OFFSET 0 10 0"), 13, "OFFSET 0 nan 0");
  expect_error(text, {"test.bvh:8", "not finite"});
}

TEST(BvhReader, AbsurdFrameCount) {
  expect_error(with_motion("MOTION\nFrames: 99999999999\nFrame Time: 0.05\n0 0 0 0 0 0 0 0 0\n"),
               {"test.bvh:17", "absurd"});
}

TEST(BvhReader, FrameCountTheFileCannotHold) {
  expect_error(with_motion("MOTION\nFrames: 500000\nFrame Time: 0.05\n0 0 0 0 0 0 0 0 0\n"),
               {"test.bvh:17", "too short"});
}

TEST(BvhReader, NegativeFrameCount) {
  expect_error(with_motion("MOTION\nFrames: -3\nFrame Time: 0.05\n"), {"test.bvh:17", "whole number"});
}

TEST(BvhReader, BadFrameTime) {
  expect_error(with_motion("MOTION\nFrames: 1\nFrame Time: 0\n0 0 0 0 0 0 0 0 0\n"), {"test.bvh:18", "Frame Time"});
  expect_error(with_motion("MOTION\nFrames: 1\nFrame Time: fast\n0 0 0 0 0 0 0 0 0\n"), {"test.bvh:18", "Frame Time"});
}

TEST(BvhReader, BadChannelCount) {
  std::string text = with_motion(kGoodMotion);
  text.replace(text.find("CHANNELS 3"), 10, "CHANNELS 9");
  expect_error(text, {"test.bvh:9", "0 to 6"});
}

TEST(BvhReader, ChannelCountDisagreesWithNames) {
  std::string text = with_motion(kGoodMotion);
  text.replace(text.find("CHANNELS 3"), 10, "CHANNELS 4");
  expect_error(text, {"test.bvh:10", "declares 4 channels", "End"});
}

TEST(BvhReader, UnknownChannelName) {
  std::string text = with_motion(kGoodMotion);
  text.replace(text.find("Zrotation Xrotation Yrotation\n    End"), 9, "Wrotation");
  expect_error(text, {"test.bvh:9", "'Wrotation' is not a channel name"});
}

TEST(BvhReader, DuplicateChannel) {
  std::string text = with_motion(kGoodMotion);
  text.replace(text.find("Zrotation Xrotation Yrotation\n    End"), 29, "Zrotation Xrotation Zrotation");
  expect_error(text, {"test.bvh:9", "twice"});
}

// A name the BVH writer could not hold (found by bvh_fuzz: DC1 bytes in a name read, then refused
// by the writer) is refused on reading, naming the line. (A brace ends a name at the lexer already.)
TEST(BvhReader, ControlCharactersAndBracesInNames) {
  for (const std::string bad : {std::string("Spine\x11\x11"), std::string("Sp\x7fine")}) {
    std::string text = with_motion(kGoodMotion);
    text.replace(text.find("JOINT Spine"), 11, "JOINT " + bad);
    expect_error(text, {"test.bvh:", "control character or a brace"});
  }
  std::string text = with_motion(kGoodMotion);
  text.replace(text.find("JOINT Spine"), 11, "JOINT Spine \xc3\xa9");  // UTF-8 is fine
  EXPECT_TRUE(read_bvh_string(text, {}, "test.bvh").ok());
}

TEST(BvhReader, DuplicateJointName) {
  std::string text = with_motion(kGoodMotion);
  text.replace(text.find("JOINT Spine"), 11, "JOINT Hips");
  expect_error(text, {"duplicate joint name 'Hips'"});
}

TEST(BvhReader, MissingBrace) {
  std::string text = with_motion(kGoodMotion);
  text.replace(text.find("  JOINT Spine\n  {"), 17, "  JOINT Spine\n");
  expect_error(text, {"test.bvh:8", "expected '{'"});
}

TEST(BvhReader, UnexpectedKeywordInJoint) {
  std::string text = with_motion(kGoodMotion);
  text.replace(text.find("    End Site"), 12, "    Bone Site");
  expect_error(text, {"test.bvh:10", "expected JOINT, End Site or '}'", "'Bone'"});
}

TEST(BvhReader, ExtraFrameLines) {
  expect_error(with_motion(kGoodMotion + "0 0 0 0 0 0 0 0 0\n"), {"test.bvh:21", "more frame lines"});
}

TEST(BvhReader, MissingFileIsIoError) {
  auto m = read_bvh_file("/no/such/file.bvh");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.status().code(), StatusCode::kIoError);
  EXPECT_NE(m.status().message().find("/no/such/file.bvh"), std::string::npos);
}

TEST(BvhReader, BadOptions) {
  BvhReadOptions o;
  o.fps_override = -1;
  EXPECT_EQ(read_bvh_string(with_motion(kGoodMotion), o).status().code(), StatusCode::kInvalidArgument);
}

TEST(BvhReader, ReadsValidFile) {
  BvhReadOptions o;
  o.unit_scale = 0.01;
  auto m = read_bvh_string(with_motion(kGoodMotion), o, "ok.bvh");
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_EQ(m->frame_count(), 2);
  EXPECT_DOUBLE_EQ(m->fps(), 20);
  ASSERT_EQ(m->joint_count(), 3);
  EXPECT_EQ(m->skeleton().joint(2).name, "Spine_End");
  EXPECT_TRUE(m->skeleton().joint(2).end_site);
  WorldPose p;
  compute_world_pose(*m, 1, &p);
  // Root at (0.01, 0.9, 0); Spine rotated 90 degrees about Z swings the end site to -X.
  EXPECT_LT((p.positions[1] - Vec3(0.01, 1.0, 0)).norm(), 1e-12);
  EXPECT_LT((p.positions[2] - Vec3(0.01 - 0.05, 1.0, 0)).norm(), 1e-12);
}

TEST(BvhReader, PositionChannelsBelowRootReplaceOffset) {
  const std::string text =
      "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
      "JOINT B\n{\nOFFSET 0 10 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n}\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.0333333\n0 0 0 0 0 0 0 20 0 0 0 0\n";
  BvhReadOptions o;
  o.unit_scale = 0.01;
  auto m = read_bvh_string(text, o);
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_DOUBLE_EQ(m->fps(), 30);  // 1 / 0.0333333 snaps to 30
  WorldPose p;
  compute_world_pose(*m, 0, &p);
  EXPECT_NEAR(p.positions[1].y(), 0.20, 1e-12);
}

TEST(BvhReader, FrameRateOverride) {
  BvhReadOptions o;
  o.unit_scale = 0.01;
  o.fps_override = 60;
  auto m = read_bvh_string(with_motion(kGoodMotion), o);
  ASSERT_TRUE(m.ok());
  EXPECT_DOUBLE_EQ(m->fps(), 60);
}

TEST(BvhReader, UnitNames) {
  EXPECT_DOUBLE_EQ(parse_unit_scale("cm"), 0.01);
  EXPECT_DOUBLE_EQ(parse_unit_scale("cmu"), 0.056444);
  EXPECT_DOUBLE_EQ(parse_unit_scale("0.5"), 0.5);
  EXPECT_DOUBLE_EQ(parse_unit_scale("furlong"), 0.0);
  EXPECT_DOUBLE_EQ(parse_unit_scale("-1"), 0.0);
}

}  // namespace
}  // namespace meo

#include "meo/core/bvh/bvh_writer.hpp"
#include "meo/core/limits.hpp"

namespace meo {
namespace {

// Found by the fuzzer: huge (but finite) values overflowed the writer's number buffer.
TEST(BvhReader, HugeValuesWriteAndReadBack) {
  std::string text = with_motion(kGoodMotion);
  text.replace(text.find("OFFSET 0 10 0"), 13, "OFFSET 0 1e300 0");
  BvhReadOptions o;
  o.unit_scale = 1;
  // Past the bvh_value limit by default (docs/LIMITS.md); raised, the writer's path is exercised.
  EXPECT_EQ(read_bvh_string(text, o).status().code(), StatusCode::kParseError);
  ASSERT_TRUE(set_limit("bvh_value", 1e308).ok());
  auto m = read_bvh_string(text, o);
  ASSERT_TRUE(m.ok()) << m.status().message();
  auto back = read_bvh_string(write_bvh_string(*m), o);
  reset_limits();
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_DOUBLE_EQ(back->skeleton().joint(1).offset.y(), 1e300);
}

}  // namespace
}  // namespace meo
