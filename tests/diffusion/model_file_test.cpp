// Hostile model folders (issue 17): every bad sidecar field and every damaged weights file is a
// clear status naming the file and the field (include/meo/diffusion/diffusion_infiller.hpp lists
// the codes), never a crash or an exception; a good folder still loads afterwards. The cases are
// generated from a copy of the shipped model (models/, or $MEO_MODEL_DIR) in a temporary folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "meo/diffusion/diffusion_infiller.hpp"
#include "meo/diffusion/sidecar.hpp"

namespace meo::diffusion {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

const char* code_name(StatusCode c) {
  switch (c) {
    case StatusCode::kOk:
      return "ok";
    case StatusCode::kInvalidArgument:
      return "InvalidArgument";
    case StatusCode::kIoError:
      return "IoError";
    case StatusCode::kParseError:
      return "ParseError";
    case StatusCode::kUnsupported:
      return "Unsupported";
    default:
      return "other";
  }
}

// A copy of the shipped model; each case damages one file and restores it after.
class ModelFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("meo_model_file_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const fs::path from = default_model_dir();
    for (const char* f : {"root.json", "root.pt", "body.json", "body.pt"}) fs::copy_file(from / f, dir_ / f);
    for (const char* f : {"root.json", "body.json"}) sidecars_[f] = json::parse(read_text(dir_ / f));
  }
  void TearDown() override { fs::remove_all(dir_); }

  void restore() {
    const fs::path from = default_model_dir();
    for (const char* f : {"root.json", "root.pt", "body.json", "body.pt"}) {
      fs::remove_all(dir_ / f);
      fs::copy_file(from / f, dir_ / f);
    }
  }

  // Loads the folder after `damage` and expects `code` with every one of `words` in the message.
  void expect(const std::string& name, const std::function<void()>& damage, StatusCode code,
              const std::vector<std::string>& words) {
    SCOPED_TRACE(name);
    damage();
    auto m = load_model(dir_.string());
    std::printf("  %-34s %-16s %s\n", name.c_str(), code_name(m.ok() ? StatusCode::kOk : m.status().code()),
                m.ok() ? "" : m.status().message().substr(0, 140).c_str());
    ASSERT_FALSE(m.ok()) << name << " loaded";
    EXPECT_EQ(m.status().code(), code) << m.status().message();
    for (const auto& w : words) EXPECT_NE(m.status().message().find(w), std::string::npos) << m.status().message();
    restore();
  }

  // Damages the parsed body.json (or root.json) with `edit` and writes it back.
  std::function<void()> edit(const char* file, std::function<void(json&)> change) {
    return [this, file, change] {
      json j = sidecars_[file];
      change(j);
      write_text(dir_ / file, j.dump(1));
    };
  }

  fs::path dir_;
  std::map<std::string, json> sidecars_;
};

TEST_F(ModelFile, BadSidecarsAreClearStatuses) {
  ASSERT_TRUE(load_model(dir_.string()).ok());
  using C = StatusCode;
  const std::string body = (dir_ / "body.json").string(), root = (dir_ / "root.json").string();
  // Shapes out of range: before any tensor is built (heads 0 was SIGFPE in MultiheadAttention).
  expect("heads 0", edit("body.json", [](json& j) { j["config"]["heads"] = 0; }), C::kInvalidArgument,
         {body, "config.heads is 0", "between 1 and 64"});
  expect("heads 3", edit("body.json", [](json& j) { j["config"]["heads"] = 3; }), C::kInvalidArgument,
         {body, "config.width 128 is not a multiple of config.heads 3"});
  expect("layers -1", edit("body.json", [](json& j) { j["config"]["layers"] = -1; }), C::kInvalidArgument,
         {body, "config.layers is -1"});
  expect("diffusion_steps 0", edit("root.json", [](json& j) { j["config"]["diffusion_steps"] = 0; }),
         C::kInvalidArgument, {root, "config.diffusion_steps is 0"});
  expect("frames 2e9", edit("body.json", [](json& j) { j["config"]["frames"] = 2e9; }), C::kInvalidArgument,
         {body, "config.frames is 2000000000", "between 2 and 1024"});
  expect("frames 2.5", edit("body.json", [](json& j) { j["config"]["frames"] = 2.5; }), C::kInvalidArgument,
         {body, "config.frames must be a whole number"});
  expect("width 1e6", edit("body.json", [](json& j) { j["config"]["width"] = 1e6; }), C::kInvalidArgument,
         {body, "config.width is 1000000"});
  expect("width 4096 x 64 layers",
         edit("body.json",
              [](json& j) {
                j["config"]["width"] = 4096;
                j["config"]["layers"] = 64;
              }),
         C::kInvalidArgument, {body, "parameters"});
  expect("channels 136", edit("body.json", [](json& j) { j["config"]["channels"] = 136; }), C::kInvalidArgument,
         {body, "config.channels is 136"});
  expect("dropout 1.5", edit("body.json", [](json& j) { j["config"]["dropout"] = 1.5; }), C::kInvalidArgument,
         {body, "config.dropout"});
  expect("frames 30 (weights of 60)", edit("body.json", [](json& j) { j["config"]["frames"] = 30; }),
         C::kInvalidArgument, {"body.pt", "position"});
  // Roles.
  expect("role tail", edit("body.json", [](json& j) { j["config"]["role"] = "tail"; }), C::kInvalidArgument,
         {body, "unknown model role \"tail\""});
  expect("role root in body.json", edit("body.json", [](json& j) { j["config"]["role"] = "root"; }),
         C::kInvalidArgument, {body, "holds a \"root\" model"});
  // Types and missing fields: an unreadable sidecar.
  expect("heads \"four\"", edit("body.json", [](json& j) { j["config"]["heads"] = "four"; }), C::kParseError,
         {body, "config.heads must be a number, got a string"});
  expect("no config.seed", edit("body.json", [](json& j) { j["config"].erase("seed"); }), C::kParseError,
         {body, "config.seed is missing"});
  expect("no config", edit("root.json", [](json& j) { j.erase("config"); }), C::kParseError,
         {root, "config is missing"});
  expect("no features.fps", edit("body.json", [](json& j) { j["features"].erase("fps"); }), C::kParseError,
         {body, "features.fps is missing"});
  expect("no features", edit("body.json", [](json& j) { j.erase("features"); }), C::kParseError,
         {body, "features is missing"});
  expect("mean[3] \"x\"", edit("body.json", [](json& j) { j["features"]["mean"][3] = "x"; }), C::kParseError,
         {body, "features.mean[3] must be a number"});
  expect("steps \"many\"", edit("body.json", [](json& j) { j["steps"] = "many"; }), C::kParseError,
         {body, "steps must be a number"});
  expect("format other", edit("root.json", [](json& j) { j["format"] = "other"; }), C::kParseError,
         {root, "not a meo model sidecar"});
  expect("version \"1\"", edit("root.json", [](json& j) { j["version"] = "1"; }), C::kParseError,
         {root, "version must be a number"});
  expect("version 2", edit("root.json", [](json& j) { j["version"] = 2; }), C::kUnsupported,
         {root, "version 2", "reads version 1"});
  expect("not JSON", [&] { write_text(root, read_text(root).substr(0, 500)); }, C::kParseError, {root, "not JSON"});
  expect("a JSON array", [&] { write_text(body, "[1, 2, 3]"); }, C::kParseError, {body, "not a meo model sidecar"});
  // Features: values the infill divides by or multiplies with.
  expect(
      "std all zero",
      edit("body.json", [](json& j) { j["features"]["std"] = std::vector<double>(j["features"]["std"].size(), 0.0); }),
      C::kInvalidArgument, {body, "features.std[0] is 0", "at least 1e-06"});
  expect("mean of 136", edit("body.json", [](json& j) { j["features"]["mean"].erase(0); }), C::kInvalidArgument,
         {body, "features.mean has 136 values; config.channels is 137"});
  expect("std[5] 1e39", edit("body.json", [](json& j) { j["features"]["std"][5] = 1e39; }), C::kInvalidArgument,
         {body, "features.std[5] is 1e+39", "finite"});
  expect("mean[0] 1e999 (text)",
         [&] {
           std::string t = read_text(body);
           const auto at = t.find("\"mean\": [") + 9;
           const auto end = t.find(',', at);
           write_text(body, t.replace(at, end - at, "1e999"));
         },
         C::kParseError, {body, "not JSON", "number overflow"});
  expect("fps 0", edit("body.json", [](json& j) { j["features"]["fps"] = 0; }), C::kInvalidArgument,
         {body, "features.fps is 0"});
  expect("limb_share -1", edit("body.json", [](json& j) { j["limb_share"] = -1; }), C::kInvalidArgument,
         {body, "limb_share is -1"});
  expect("features differ",
         [&] {
           json j = sidecars_["root.json"];
           j["features"]["std"][7] = j["features"]["std"][7].get<double>() * 2;
           write_text(root, j.dump(1));
         },
         C::kInvalidArgument, {"root.json and body.json were trained on different features"});
  // Files that are not sidecars.
  expect("root.json a folder",
         [&] {
           fs::remove(root);
           fs::create_directory(root);
         },
         C::kIoError, {root, "not a regular file"});
  expect("body.json of 17 MB", [&] { write_text(body, read_text(body) + std::string(17u << 20, ' ')); },
         C::kInvalidArgument, {body, "bytes; a model sidecar is at most"});
  expect("no body.json", [&] { fs::remove(body); }, C::kIoError, {body, "no model file here"});
  ASSERT_TRUE(load_model(dir_.string()).ok()) << "the restored folder no longer loads";
}

TEST_F(ModelFile, BadWeightsAreClearStatuses) {
  using C = StatusCode;
  const std::string pt = (dir_ / "body.pt").string();
  const auto size = fs::file_size(pt);
  expect("body.pt truncated", [&] { fs::resize_file(pt, size / 2); }, C::kIoError, {pt, "damaged"});
  expect("body.pt empty", [&] { fs::resize_file(pt, 0); }, C::kIoError, {pt});
  expect("body.pt garbage",
         [&] {
           std::mt19937 rng(7);
           std::string g(4096, '\0');
           for (auto& ch : g) ch = static_cast<char>(rng());
           write_text(pt, g);
         },
         C::kIoError, {pt});
  expect("body.pt tail zeroed (zip directory)",
         [&] {
           std::string t = read_text(pt);
           std::fill(t.end() - 2048, t.end(), '\0');
           write_text(pt, t);
         },
         C::kIoError, {pt});
  expect("root.pt as body.pt",
         [&] {
           fs::remove(pt);
           fs::copy_file(dir_ / "root.pt", pt);
         },
         C::kInvalidArgument, {pt, "another network", "3 layers"});
  expect("body.pt as root.pt",
         [&] {
           fs::remove(dir_ / "root.pt");
           fs::copy_file(pt, dir_ / "root.pt");
         },
         C::kInvalidArgument, {(dir_ / "root.pt").string(), "another shape"});
  expect("body.pt missing", [&] { fs::remove(pt); }, C::kIoError, {pt, "missing"});
  expect("body.pt a folder",
         [&] {
           fs::remove(pt);
           fs::create_directory(pt);
         },
         C::kIoError, {pt, "not a regular file"});
  ASSERT_TRUE(load_model(dir_.string()).ok()) << "the restored folder no longer loads";
}

// The validator alone (torch-free, what sidecar_fuzz runs): the shipped sidecars pass and give
// the loader's numbers.
TEST_F(ModelFile, ShippedSidecarsValidate) {
  for (const char* f : {"root.json", "body.json"}) {
    auto s = parse_sidecar(read_text(dir_ / f), f);
    ASSERT_TRUE(s.ok()) << s.status().message();
    EXPECT_EQ(s->config.channels, 137);
    EXPECT_EQ(s->mean.size(), 137u);
    EXPECT_EQ(s->std.size(), 137u);
    EXPECT_EQ(s->fps, 20.0);
    EXPECT_GT(s->steps, 0);
    EXPECT_LT(estimated_parameters(s->config), kMaxModelParameters);
  }
  auto body = parse_sidecar(read_text(dir_ / "body.json"), "body.json");
  ASSERT_TRUE(body.ok());
  EXPECT_EQ(body->config.role, Role::kBody);
  EXPECT_DOUBLE_EQ(body->limb_share, 0.4);
}

}  // namespace
}  // namespace meo::diffusion
