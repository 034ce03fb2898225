#include "meo/core/rig/rig_map.hpp"

#include <gtest/gtest.h>

#include "manifest.hpp"
#include "meo/core/bvh/bvh_reader.hpp"

namespace meo {
namespace {

TEST(RigMap, JsonErrors) {
  EXPECT_EQ(parse_rig_map_json("{", "m.json").status().code(), StatusCode::kParseError);
  EXPECT_EQ(parse_rig_map_json("[]", "m.json").status().code(), StatusCode::kParseError);
  // Fields of the wrong type are errors, never an escaping JSON exception (found by rig_map_fuzz).
  auto f = parse_rig_map_json(R"({"format":5})", "m.json");
  EXPECT_EQ(f.status().code(), StatusCode::kParseError);
  EXPECT_NE(f.status().message().find("\"format\""), std::string::npos) << f.status().message();
  auto n = parse_rig_map_json(R"({"format":"meo-rig-map","version":1,"joints":{},"name":5})", "m.json");
  EXPECT_EQ(n.status().code(), StatusCode::kParseError);
  EXPECT_NE(n.status().message().find("\"name\" must be a string"), std::string::npos) << n.status().message();
  auto v = parse_rig_map_json(R"({"format":"meo-rig-map","version":7,"joints":{}})", "m.json");
  EXPECT_EQ(v.status().code(), StatusCode::kUnsupported);
  auto bad = parse_rig_map_json(R"({"format":"meo-rig-map","version":1,"joints":{"left_knuckle":"X"}})", "m.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("left_knuckle"), std::string::npos);
  EXPECT_NE(bad.status().message().find("left_knee"), std::string::npos);  // lists the allowed names
  auto type = parse_rig_map_json(R"({"format":"meo-rig-map","version":1,"joints":{"pelvis":3}})", "m.json");
  EXPECT_EQ(type.status().code(), StatusCode::kParseError);
  EXPECT_EQ(read_rig_map_json("/no/such/map.json").status().code(), StatusCode::kIoError);
  EXPECT_EQ(builtin_rig_map("nope").status().code(), StatusCode::kInvalidArgument);
}

TEST(RigMap, DetectsEveryRigInTheData) {
  const struct {
    const char* file;
    const char* rig;
  } cases[] = {{"cmu-cc/001_01.bvh", "cc"},
               {"cmu-daz/martial/03.bvh", "daz"},
               {"cmu-mb/01_01.bvh", "cmu31"},
               {"cmu-mb/131_01.bvh", "cmu31"},
               {"bandai-eval/dataset-1_bow_normal_001.bvh", "bandai"}};
  for (const auto& c : cases) {
    auto m = read_bvh_file(test::mocap_file(c.file));
    ASSERT_TRUE(m.ok()) << m.status().message();
    auto r = detect_rig(m->skeleton());
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_EQ(r->name, c.rig) << c.file;
  }
}

// Renaming the CMU rig's joints to Mixamo names (with a namespace) is detected as Mixamo.
TEST(RigMap, MixamoNamesWithNamespace) {
  auto m = read_bvh_file(test::mocap_file("cmu-mb/01_01.bvh"));
  ASSERT_TRUE(m.ok());
  Skeleton sk;
  for (const Joint& j : m->skeleton().joints()) {
    Joint c = j;
    if (c.name == "LowerBack")
      c.name = "Spine";
    else if (c.name == "Spine")
      c.name = "Spine1";
    else if (c.name == "Spine1")
      c.name = "Spine2";
    c.name = "mixamorig:" + c.name;
    sk.add_joint(c);
  }
  auto r = detect_rig(sk);
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->name, "mixamo");
  EXPECT_EQ(sk.joint(r->source_joint[canonical::kSpine3]).name, "mixamorig:Spine2");
}

TEST(RigMap, JsonMapResolves) {
  auto m = read_bvh_file(test::mocap_file("cmu-daz/martial/03.bvh"));
  ASSERT_TRUE(m.ok());
  auto map = parse_rig_map_json(R"({"format":"meo-rig-map","version":1,"name":"mine","joints":{
    "pelvis":"hip","left_hip":"lThigh","right_hip":"rThigh","left_knee":"lShin","right_knee":"rShin",
    "left_ankle":"lFoot","right_ankle":"rFoot","neck":"neck","head":"head","left_shoulder":"lShldr",
    "right_shoulder":"rShldr","left_elbow":"lForeArm","right_elbow":"rForeArm","left_wrist":["LeftHand","lHand"],
    "right_wrist":"rHand"}})");
  ASSERT_TRUE(map.ok()) << map.status().message();
  auto r = resolve_rig_map(*map, m->skeleton());
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(m->skeleton().joint(r->source_joint[canonical::kLeftWrist]).name, "lHand");
  EXPECT_EQ(r->source_joint[canonical::kSpine2], -1);
  // The same map misses joints on another rig, and says which.
  auto cc = read_bvh_file(test::mocap_file("cmu-cc/001_01.bvh"));
  ASSERT_TRUE(cc.ok());
  auto miss = resolve_rig_map(*map, cc->skeleton());
  ASSERT_FALSE(miss.ok());
  EXPECT_EQ(miss.status().code(), StatusCode::kRigError);
  EXPECT_NE(miss.status().message().find("pelvis"), std::string::npos);
}

}  // namespace
}  // namespace meo
