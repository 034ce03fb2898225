// read_fbx_file through the module libmeo_fbx.so (docs/FORMATS.md, "FBX"), on small ASCII FBX
// files written here: units, axes and resampling of a two-bone chain, and the errors for files that
// are not FBX, truncated, without animation, with keys that are not numbers, or past the limits.
// Files Blender writes are tested by fbx_blender_test (label host).
#include "meo/core/io/fbx_reader.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "meo/core/fk.hpp"
#include "meo/core/limits.hpp"

namespace meo {
namespace {

std::string temp_dir() {
  static const std::string dir = [] {
    char tmpl[] = "/tmp/meo_fbx_reader_test_XXXXXX";
    const char* d = ::mkdtemp(tmpl);
    return std::string(d ? d : "/tmp");
  }();
  return dir;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = temp_dir() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

constexpr long long kSecond = 46186158000LL;  // FBX time units per second

// An ASCII FBX: Hips (1 m up, in the file's unit) with a child Spine 0.5 m above it, animated over
// one second at 30 fps: Hips turns 90 degrees about the file's up axis and moves 2 m along its
// front axis. `unit_cm` is UnitScaleFactor; `up` 1 (Y) or 2 (Z, front -Y as 3ds Max writes).
// `wrapped`: as Blender writes an armature, the chain sits under a constant Null ("Armature") that
// scales it by 10, and a Null helper ("Helper", 0.25 m) lies between Hips and Spine, which turns
// as the hips do (so 180 degrees in all at the end).
std::string chain_fbx(double unit_cm, int up, bool animated = true, const std::string& angle_end = "90",
                      bool wrapped = false) {
  const double m = 100.0 / unit_cm / (wrapped ? 10 : 1);  // file units per metre (under the Null)
  auto vec = [&](double x, double y, double z) {          // a Y-up vector in the file's axes, file units
    std::ostringstream s;
    if (up == 1)
      s << x * m << "," << y * m << "," << z * m;
    else
      s << x * m << "," << -z * m << "," << y * m;
    return s.str();
  };
  const char* up_curve = up == 1 ? "d|Y" : "d|Z";
  const char* front_curve = up == 1 ? "d|Z" : "d|Y";
  const std::string front_end = std::to_string((up == 1 ? 2.0 : -2.0) * m);
  std::ostringstream f;
  f << "; FBX 7.4.0 project file\n"
       "FBXHeaderExtension:  {\n\tFBXHeaderVersion: 1003\n\tFBXVersion: 7400\n}\n"
       "GlobalSettings:  {\n\tVersion: 1000\n\tProperties70:  {\n"
    << "\t\tP: \"UpAxis\", \"int\", \"Integer\", \"\"," << up << "\n"
    << "\t\tP: \"UpAxisSign\", \"int\", \"Integer\", \"\",1\n"
    << "\t\tP: \"FrontAxis\", \"int\", \"Integer\", \"\"," << (up == 1 ? 2 : 1) << "\n"
    << "\t\tP: \"FrontAxisSign\", \"int\", \"Integer\", \"\"," << (up == 1 ? 1 : -1) << "\n"
    << "\t\tP: \"CoordAxis\", \"int\", \"Integer\", \"\",0\n"
    << "\t\tP: \"CoordAxisSign\", \"int\", \"Integer\", \"\",1\n"
    << "\t\tP: \"UnitScaleFactor\", \"double\", \"Number\", \"\"," << unit_cm << "\n"
    << "\t\tP: \"TimeMode\", \"enum\", \"\", \"\",6\n"
    << "\t}\n}\n"
    << "Objects:  {\n"
    << "\tModel: 100, \"Model::Hips\", \"LimbNode\" {\n\t\tVersion: 232\n\t\tProperties70:  {\n"
    << "\t\t\tP: \"Lcl Translation\", \"Lcl Translation\", \"\", \"A\"," << vec(0, 1, 0) << "\n\t\t}\n\t}\n"
    << "\tModel: 101, \"Model::Spine\", \"LimbNode\" {\n\t\tVersion: 232\n\t\tProperties70:  {\n"
    << "\t\t\tP: \"Lcl Translation\", \"Lcl Translation\", \"\", \"A\"," << vec(0, wrapped ? 0.25 : 0.5, 0)
    << "\n\t\t}\n\t}\n";
  if (wrapped) {
    f << "\tModel: 90, \"Model::Armature\", \"Null\" {\n\t\tVersion: 232\n\t\tProperties70:  {\n"
      << "\t\t\tP: \"Lcl Scaling\", \"Lcl Scaling\", \"\", \"A\",10,10,10\n\t\t}\n\t}\n"
      << "\tModel: 95, \"Model::Helper\", \"Null\" {\n\t\tVersion: 232\n\t\tProperties70:  {\n"
      << "\t\t\tP: \"Lcl Translation\", \"Lcl Translation\", \"\", \"A\"," << vec(0, 0.25, 0) << "\n\t\t}\n\t}\n";
  }
  if (animated) {
    auto curve = [&](int id, const std::string& a, const std::string& b) {
      f << "\tAnimationCurve: " << id << ", \"AnimCurve::\", \"\" {\n\t\tDefault: 0\n\t\tKeyVer: 4008\n"
        << "\t\tKeyTime: *2 {\n\t\t\ta: 0," << kSecond << "\n\t\t}\n"
        << "\t\tKeyValueFloat: *2 {\n\t\t\ta: " << a << "," << b << "\n\t\t}\n"
        << "\t\tKeyAttrFlags: *1 {\n\t\t\ta: 8452\n\t\t}\n"
        << "\t\tKeyAttrDataFloat: *4 {\n\t\t\ta: 0,0,218434821,0\n\t\t}\n"
        << "\t\tKeyAttrRefCount: *1 {\n\t\t\ta: 2\n\t\t}\n\t}\n";
    };
    f << "\tAnimationStack: 200, \"AnimStack::Take 001\", \"\" {\n\t\tProperties70:  {\n"
      << "\t\t\tP: \"LocalStop\", \"KTime\", \"Time\", \"\"," << kSecond << "\n"
      << "\t\t\tP: \"ReferenceStop\", \"KTime\", \"Time\", \"\"," << kSecond << "\n\t\t}\n\t}\n"
      << "\tAnimationLayer: 201, \"AnimLayer::BaseLayer\", \"\" {\n\t}\n"
      << "\tAnimationCurveNode: 300, \"AnimCurveNode::R\", \"\" {\n\t\tProperties70:  {\n"
      << "\t\t\tP: \"d|X\", \"Number\", \"\", \"A\",0\n\t\t\tP: \"d|Y\", \"Number\", \"\", \"A\",0\n"
      << "\t\t\tP: \"d|Z\", \"Number\", \"\", \"A\",0\n\t\t}\n\t}\n"
      << "\tAnimationCurveNode: 301, \"AnimCurveNode::T\", \"\" {\n\t\tProperties70:  {\n"
      << "\t\t\tP: \"d|X\", \"Number\", \"\", \"A\",0\n\t\t\tP: \"d|Y\", \"Number\", \"\", \"A\",0\n"
      << "\t\t\tP: \"d|Z\", \"Number\", \"\", \"A\",0\n\t\t}\n\t}\n";
    curve(400, "0", angle_end);                        // rotation about the up axis, degrees
    curve(401, "0", front_end);                        // translation along the front axis
    curve(402, std::to_string(m), std::to_string(m));  // height: 1 m, constant
    if (wrapped) {
      f << "\tAnimationCurveNode: 302, \"AnimCurveNode::R\", \"\" {\n\t\tProperties70:  {\n"
        << "\t\t\tP: \"d|X\", \"Number\", \"\", \"A\",0\n\t\t\tP: \"d|Y\", \"Number\", \"\", \"A\",0\n"
        << "\t\t\tP: \"d|Z\", \"Number\", \"\", \"A\",0\n\t\t}\n\t}\n";
      curve(403, "0", angle_end);
    }
  }
  if (wrapped) {
    f << "}\nConnections:  {\n\tC: \"OO\",90,0\n\tC: \"OO\",100,90\n\tC: \"OO\",95,100\n\tC: \"OO\",101,95\n";
  } else {
    f << "}\nConnections:  {\n\tC: \"OO\",100,0\n\tC: \"OO\",101,100\n";
  }
  if (animated) {
    f << "\tC: \"OO\",201,200\n\tC: \"OO\",300,201\n\tC: \"OO\",301,201\n"
      << "\tC: \"OP\",300,100, \"Lcl Rotation\"\n\tC: \"OP\",301,100, \"Lcl Translation\"\n"
      << "\tC: \"OP\",400,300, \"" << up_curve << "\"\n"
      << "\tC: \"OP\",401,301, \"" << front_curve << "\"\n"
      << "\tC: \"OP\",402,301, \"" << up_curve << "\"\n";
    if (wrapped) {
      f << "\tC: \"OO\",302,201\n\tC: \"OP\",302,101, \"Lcl Rotation\"\n\tC: \"OP\",403,302, \"" << up_curve << "\"\n";
    }
  }
  f << "}\n";
  return f.str();
}

// First: with no module where MEO_MODULE_DIR points, reading is kUnsupported naming the module
// (a module once loaded stays loaded, so this runs before any other test).
TEST(FbxReader, AAAWithoutTheModuleIsUnsupportedNamingIt) {
  const char* dir = std::getenv("MEO_MODULE_DIR");
  const std::string saved = dir ? dir : "";
  ::setenv("MEO_MODULE_DIR", (temp_dir() + "/no_modules_here").c_str(), 1);
  const std::string path = write("chain.fbx", chain_fbx(1, 1));
  auto r = read_fbx_file(path);
  if (saved.empty())
    ::unsetenv("MEO_MODULE_DIR");
  else
    ::setenv("MEO_MODULE_DIR", saved.c_str(), 1);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kUnsupported);
  EXPECT_NE(r.status().message().find(path), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("libmeo_fbx.so"), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("no_modules_here"), std::string::npos) << r.status().message();
}

struct Expect {
  double unit_cm;
  int up;
};

class FbxChain : public ::testing::TestWithParam<Expect> {};

TEST_P(FbxChain, ReadsMetresYUpResampled) {
  const Expect e = GetParam();
  const std::string path =
      write("chain_" + std::to_string(e.up) + "_" + std::to_string(static_cast<int>(e.unit_cm * 100)) + ".fbx",
            chain_fbx(e.unit_cm, e.up));
  auto r = read_fbx_file(path);
  ASSERT_TRUE(r.ok()) << r.status().message();
  const Motion& m = *r;
  ASSERT_EQ(m.joint_count(), 2);
  EXPECT_EQ(m.skeleton().joint(0).name, "Hips");
  EXPECT_EQ(m.skeleton().joint(1).name, "Spine");
  EXPECT_DOUBLE_EQ(m.fps(), 30.0);
  ASSERT_EQ(m.frame_count(), 31);
  EXPECT_NEAR(m.source_unit_scale(), e.unit_cm * 0.01, 1e-12);
  WorldPose p;
  compute_world_pose(m, 0, &p);
  EXPECT_NEAR((p.positions[0] - Vec3(0, 1, 0)).norm(), 0, 1e-5);
  EXPECT_NEAR((p.positions[1] - Vec3(0, 1.5, 0)).norm(), 0, 1e-5);
  compute_world_pose(m, 30, &p);
  EXPECT_NEAR((p.positions[0] - Vec3(0, 1, 2)).norm(), 0, 1e-5) << p.positions[0].transpose();
  // 90 degrees about Y: the spine still points up; the hips' +Z turns to +X.
  EXPECT_NEAR((p.positions[1] - Vec3(0, 1.5, 2)).norm(), 0, 1e-5);
  EXPECT_NEAR((p.rotations[0] * Vec3(0, 0, 1) - Vec3(1, 0, 0)).norm(), 0, 1e-5);
  compute_world_pose(m, 15, &p);
  EXPECT_NEAR((p.positions[0] - Vec3(0, 1, 1)).norm(), 0, 1e-5);

  MotionReadOptions o;
  o.sample_fps = 10;
  auto ten = read_fbx_file(path, o);
  ASSERT_TRUE(ten.ok()) << ten.status().message();
  EXPECT_EQ(ten->frame_count(), 11);
  o = {};
  o.unit_scale = 1.0;  // "one file unit is a metre" overrides the file
  auto metres = read_fbx_file(path, o);
  ASSERT_TRUE(metres.ok());
  compute_world_pose(*metres, 0, &p);
  EXPECT_NEAR(p.positions[0].y(), 100.0 / e.unit_cm, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(UnitsAndAxes, FbxChain,
                         ::testing::Values(Expect{1, 1}, Expect{100, 1}, Expect{2.54, 2}, Expect{1, 2}));

// Blender's armature Null is folded into the root, the helper Null into Spine; lengths honour the
// Null's scale.
TEST(FbxReader, FoldsTheArmatureNullAndHelpers) {
  for (int up : {1, 2}) {
    const std::string path = write("wrapped" + std::to_string(up) + ".fbx", chain_fbx(1, up, true, "90", true));
    auto r = read_fbx_file(path);
    ASSERT_TRUE(r.ok()) << r.status().message();
    ASSERT_EQ(r->joint_count(), 2);
    EXPECT_EQ(r->skeleton().joint(0).name, "Hips");
    EXPECT_EQ(r->skeleton().joint(1).name, "Spine");
    EXPECT_NEAR((r->skeleton().joint(1).offset - Vec3(0, 0.5, 0)).norm(), 0, 1e-5);
    WorldPose p;
    compute_world_pose(*r, 0, &p);
    EXPECT_NEAR((p.positions[0] - Vec3(0, 1, 0)).norm(), 0, 1e-5) << p.positions[0].transpose();
    EXPECT_NEAR((p.positions[1] - Vec3(0, 1.5, 0)).norm(), 0, 1e-5) << p.positions[1].transpose();
    compute_world_pose(*r, 30, &p);
    EXPECT_NEAR((p.positions[0] - Vec3(0, 1, 2)).norm(), 0, 1e-5) << p.positions[0].transpose();
    EXPECT_NEAR((p.positions[1] - Vec3(0, 1.5, 2)).norm(), 0, 1e-5) << p.positions[1].transpose();
    EXPECT_NEAR((p.rotations[1] * Vec3(0, 0, 1) - Vec3(0, 0, -1)).norm(), 0, 1e-5);
  }
}

TEST(FbxReader, ListsAndPicksAnimations) {
  const std::string path = write("pick.fbx", chain_fbx(1, 1));
  auto names = list_fbx_animations(path);
  ASSERT_TRUE(names.ok()) << names.status().message();
  ASSERT_EQ(names->size(), 1u);
  EXPECT_EQ((*names)[0], "Take 001");
  MotionReadOptions o;
  o.animation = "Take 001";
  EXPECT_TRUE(read_fbx_file(path, o).ok());
  o.animation = "0";
  EXPECT_TRUE(read_fbx_file(path, o).ok());
  o.animation = "Dance";
  auto r = read_fbx_file(path, o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("no animation \"Dance\""), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find("\"Take 001\""), std::string::npos) << r.status().message();
}

void expect_error(const std::string& path, const std::string& words, const MotionReadOptions& o = {}) {
  auto r = read_fbx_file(path, o);
  ASSERT_FALSE(r.ok()) << path << " was read";
  EXPECT_NE(r.status().message().find(path), std::string::npos) << r.status().message();
  EXPECT_NE(r.status().message().find(words), std::string::npos) << r.status().message();
}

TEST(FbxReader, NotAnFbxFile) {
  expect_error(write("notes.fbx", "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n}\n"), "not an FBX file");
  expect_error(write("empty.fbx", ""), "not an FBX file");
  expect_error(write("binary.fbx", std::string("\x89PNG\r\n\x1a\n\0\0\0", 11)), "not an FBX file");
  auto l = list_fbx_animations(write("notes2.fbx", "just text"));
  EXPECT_FALSE(l.ok());
  const std::string dir = temp_dir() + "/folder.fbx";
  ::mkdir(dir.c_str(), 0755);
  expect_error(dir, "directory");
  expect_error(temp_dir() + "/missing.fbx", "missing.fbx");
}

TEST(FbxReader, TruncatedFiles) {
  const std::string full = chain_fbx(1, 1);
  for (double part : {0.3, 0.6, 0.95}) {
    const std::string path = write("cut" + std::to_string(static_cast<int>(part * 100)) + ".fbx",
                                   full.substr(0, static_cast<size_t>(full.size() * part)));
    auto r = read_fbx_file(path);
    ASSERT_FALSE(r.ok()) << "a " << part * 100 << "% cut was read";
    EXPECT_NE(r.status().message().find(path), std::string::npos) << r.status().message();
  }
  // A binary header and then nothing.
  expect_error(write("cut_binary.fbx", std::string("Kaydara FBX Binary  \0\x1a\0", 23)), "Assimp");
}

TEST(FbxReader, NoAnimation) { expect_error(write("still.fbx", chain_fbx(1, 1, false)), "no animation"); }

TEST(FbxReader, KeysThatAreNotNumbers) {
  auto r = read_fbx_file(write("nan.fbx", chain_fbx(1, 1, true, "nan")));
  if (r.ok()) {
    // Assimp 5.2's ASCII parser reads "nan" as 0; whatever it makes of it, no NaN comes back.
    WorldPose p;
    compute_world_pose(*r, r->frame_count() - 1, &p);
    EXPECT_TRUE(p.rotations[0].coeffs().allFinite());
    EXPECT_TRUE(p.positions[1].allFinite());
  } else {
    EXPECT_NE(r.status().message().find("nan.fbx"), std::string::npos) << r.status().message();
    EXPECT_NE(r.status().message().find("not finite"), std::string::npos) << r.status().message();
  }
}

TEST(FbxReader, PastTheLimits) {
  const std::string path = write("limits.fbx", chain_fbx(1, 1));
  ASSERT_TRUE(set_limit("frames", 10).ok());
  expect_error(path, "frames limit");
  reset_limits();
  ASSERT_TRUE(set_limit("joints", 1).ok());
  expect_error(path, "joints limit");
  reset_limits();
  MotionReadOptions o;
  o.sample_fps = 1e6;
  expect_error(path, "sample_fps", o);
  EXPECT_TRUE(read_fbx_file(path).ok());
}

}  // namespace
}  // namespace meo
