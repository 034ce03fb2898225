// Model and translator handles through the C ABI (meo_model.h): a model loaded once from a folder
// or from memory and shared by sessions on 4 threads with results bit-identical to serial runs;
// failed loads that cache nothing; translators; the older option versions; MEO_ERROR_CANCELLED's
// name. The MissingModule tests run in their own ctest entries with MEO_MODULE_DIR pointing at a
// folder without the module, or at one holding a stale module.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "manifest.hpp"
#include "meo/meo.h"

namespace {
namespace fs = std::filesystem;

const char* kKickHigher =
    "def edit():\n"
    "    load_motion(\"motion_0\")\n"
    "    do_translate(\"left_foot\", \"up\", when_joint(\"left_foot\", \"highest\"))\n"
    "    save_motion(\"motion_1\")\n";
const char* kHandUp =
    "def edit():\n"
    "    load_motion(\"motion_0\")\n"
    "    do_translate(\"right_hand\", \"up\", when_joint(\"right_hand\", \"highest\"))\n"
    "    save_motion(\"motion_1\")\n";

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

meo_motion* load_clip(const char* relative) {
  meo_motion* m = nullptr;
  EXPECT_EQ(meo_motion_load(&m, meo::test::mocap_file(relative).c_str(), nullptr), MEO_OK) << meo_last_error_message();
  return m;
}

std::string report_of(meo_session* s, int32_t index) {
  char* r = nullptr;
  EXPECT_EQ(meo_session_report_json(&r, s, index), MEO_OK) << meo_last_error_message();
  std::string out = r ? r : "";
  meo_string_free(r);
  return out;
}

// A session on `clip` with the diffusion infill on `model` (nullptr and *err set on failure).
meo_session* session_with(const meo_motion* clip, const meo_model* model, std::string* err) {
  meo_session_options o;
  meo_session_options_init(&o, MEO_SESSION_OPTIONS_VERSION);
  o.infiller = "diffusion";
  o.model = model;
  meo_session* s = nullptr;
  if (meo_session_create(&s, clip, &o) != MEO_OK) *err = meo_last_error_message();
  return s;
}

// World positions of the edited motion (canonical body) after `program` on session `s`, which is freed.
std::vector<double> edit_on(meo_session* s, const char* program, std::string* err) {
  if (s == nullptr) return {};
  int32_t index = -1;
  std::vector<double> out;
  if (meo_session_run(&index, s, program, nullptr) != MEO_OK) {
    *err = meo_last_error_message();
  } else if (report_of(s, index).find("\"infiller\": \"diffusion\"") == std::string::npos) {
    *err = "the edit did not use the diffusion infill";
  } else {
    meo_motion* m = nullptr;
    meo_session_motion(&m, s, index, 0);
    const size_t n = static_cast<size_t>(meo_motion_frame_count(m)) * meo_motion_joint_count(m) * 3;
    out.resize(n);
    if (meo_motion_joint_positions(out.data(), n, m, 0, meo_motion_frame_count(m)) != MEO_OK) {
      *err = meo_last_error_message();
    }
    meo_motion_free(m);
  }
  meo_session_free(s);
  return out;
}

std::vector<double> edit_with(const meo_motion* clip, const meo_model* model, const char* program, std::string* err) {
  return edit_on(session_with(clip, model, err), program, err);
}

bool missing_module_run() { return std::getenv("MEO_TEST_MISSING_MODULE") != nullptr; }

TEST(ModelCApi, LoadInfoAndAFailedLoadCachesNothing) {
  if (missing_module_run()) GTEST_SKIP() << "the module is absent in this run";
  meo_model* model = reinterpret_cast<meo_model*>(1);
  // A folder without a model: MEO_ERROR_IO naming the file, *out NULL.
  // One folder per process: ctest runs this program three times at once (the module variants).
  const fs::path dir = fs::temp_directory_path() / ("meo_model_capi_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_EQ(meo_model_load(&model, dir.string().c_str()), MEO_ERROR_IO);
  EXPECT_EQ(model, nullptr);
  EXPECT_NE(std::string(meo_last_error_message()).find("root.json"), std::string::npos) << meo_last_error_message();
  // The same folder once it holds the shipped model: the failure was not kept.
  for (const char* f : {"root.json", "root.pt", "body.json", "body.pt"}) {
    fs::copy_file(fs::path(MEO_TEST_MODEL_DIR) / f, dir / f);
  }
  ASSERT_EQ(meo_model_load(&model, dir.string().c_str()), MEO_OK) << meo_last_error_message();
  char* info = nullptr;
  ASSERT_EQ(meo_model_info_json(&info, model), MEO_OK) << meo_last_error_message();
  const std::string text = info;
  meo_string_free(info);
  EXPECT_NE(text.find("\"fps\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"frames\""), std::string::npos) << text;
  EXPECT_NE(text.find(dir.string()), std::string::npos) << text;
  meo_model_free(model);
  // A truncated weights file: MEO_ERROR_IO naming it; then a good load still works.
  fs::resize_file(dir / "body.pt", fs::file_size(dir / "body.pt") / 2);
  model = nullptr;
  EXPECT_EQ(meo_model_load(&model, dir.string().c_str()), MEO_ERROR_IO);
  EXPECT_NE(std::string(meo_last_error_message()).find("body.pt"), std::string::npos) << meo_last_error_message();
  EXPECT_EQ(model, nullptr);
  ASSERT_EQ(meo_model_load(&model, MEO_TEST_MODEL_DIR), MEO_OK) << meo_last_error_message();
  meo_model_free(model);
  meo_model_free(nullptr);
  fs::remove_all(dir);
  EXPECT_EQ(meo_model_load(nullptr, nullptr), MEO_ERROR_INVALID_ARGUMENT);
}

TEST(ModelCApi, FromMemory) {
  if (missing_module_run()) GTEST_SKIP() << "the module is absent in this run";
  const fs::path d = MEO_TEST_MODEL_DIR;
  const std::string rw = read_file(d / "root.pt"), rj = read_file(d / "root.json");
  const std::string bw = read_file(d / "body.pt"), bj = read_file(d / "body.json");
  ASSERT_FALSE(rw.empty());
  meo_model* model = nullptr;
  // A truncated body buffer: MEO_ERROR_IO naming it; nothing kept.
  EXPECT_EQ(meo_model_load_memory(&model, rw.data(), rw.size(), rj.c_str(), bw.data(), bw.size() / 3, bj.c_str()),
            MEO_ERROR_IO);
  EXPECT_NE(std::string(meo_last_error_message()).find("body.pt"), std::string::npos) << meo_last_error_message();
  EXPECT_EQ(model, nullptr);
  EXPECT_EQ(meo_model_load_memory(&model, rw.data(), 0, rj.c_str(), bw.data(), bw.size(), bj.c_str()),
            MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(meo_last_error_message()).find("root_size"), std::string::npos) << meo_last_error_message();
  ASSERT_EQ(meo_model_load_memory(&model, rw.data(), rw.size(), rj.c_str(), bw.data(), bw.size(), bj.c_str()), MEO_OK)
      << meo_last_error_message();
  // The model from memory edits exactly as the one from its folder.
  meo_model* from_dir = nullptr;
  ASSERT_EQ(meo_model_load(&from_dir, MEO_TEST_MODEL_DIR), MEO_OK) << meo_last_error_message();
  meo_motion* clip = load_clip("cmu-cc/002_01.bvh");
  std::string e1, e2;
  const auto a = edit_with(clip, model, kKickHigher, &e1);
  const auto b = edit_with(clip, from_dir, kKickHigher, &e2);
  ASSERT_TRUE(e1.empty()) << e1;
  ASSERT_TRUE(e2.empty()) << e2;
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  meo_motion_free(clip);
  meo_model_free(model);
  meo_model_free(from_dir);
}

TEST(ModelCApi, FourThreadsShareOneModelBitIdenticalToSerial) {
  if (missing_module_run()) GTEST_SKIP() << "the module is absent in this run";
  meo_model* model = nullptr;
  ASSERT_EQ(meo_model_load(&model, MEO_TEST_MODEL_DIR), MEO_OK) << meo_last_error_message();
  meo_motion* walk = load_clip("cmu-cc/002_01.bvh");
  meo_motion* kick = load_clip("cmu-cc/007_01.bvh");
  // Four different jobs (two clips, two edits).
  const meo_motion* clips[4] = {walk, kick, walk, kick};
  const char* programs[4] = {kKickHigher, kKickHigher, kHandUp, kHandUp};
  std::vector<std::vector<double>> serial(4), threaded(4);
  std::vector<std::string> errors(8);
  for (int i = 0; i < 4; ++i) serial[i] = edit_with(clips[i], model, programs[i], &errors[i]);
  {
    // The sessions first; then the caller's handle may go: each session holds its own reference.
    meo_session* sessions[4];
    for (int i = 0; i < 4; ++i) sessions[i] = session_with(clips[i], model, &errors[4 + i]);
    meo_model_free(model);
    std::vector<std::thread> threads;
    for (int i = 0; i < 4; ++i) {
      threads.emplace_back([&, i] { threaded[i] = edit_on(sessions[i], programs[i], &errors[4 + i]); });
    }
    for (auto& t : threads) t.join();
  }
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(errors[i].empty()) << "serial " << i << ": " << errors[i];
    ASSERT_TRUE(errors[4 + i].empty()) << "thread " << i << ": " << errors[4 + i];
    ASSERT_FALSE(serial[i].empty());
    ASSERT_EQ(serial[i].size(), threaded[i].size());
    EXPECT_EQ(std::memcmp(serial[i].data(), threaded[i].data(), serial[i].size() * sizeof(double)), 0)
        << "job " << i << " differs between the serial and the threaded run";
  }
  // The two edits of one clip differ (the comparison can fail).
  EXPECT_NE(std::memcmp(serial[0].data(), serial[2].data(), serial[0].size() * sizeof(double)), 0);
  meo_motion_free(walk);
  meo_motion_free(kick);
}

TEST(ModelCApi, TranslatorsAndOptionVersions) {
  meo_translator_options to;
  ASSERT_EQ(meo_translator_options_init(&to, MEO_TRANSLATOR_OPTIONS_VERSION), MEO_OK);
  EXPECT_EQ(meo_translator_options_init(&to, 9), MEO_ERROR_UNSUPPORTED);
  meo_translator_options_init(&to, MEO_TRANSLATOR_OPTIONS_VERSION);
  meo_translator* rules = nullptr;
  ASSERT_EQ(meo_translator_create(&rules, &to), MEO_OK) << meo_last_error_message();
  to.kind = "oracle";
  meo_translator* bad = nullptr;
  EXPECT_EQ(meo_translator_create(&bad, &to), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(meo_last_error_message()).find("oracle"), std::string::npos) << meo_last_error_message();
  EXPECT_EQ(bad, nullptr);
  if (!missing_module_run()) {
    to.kind = "llm";
    to.llm_base_url = "ftp://example.invalid";
    to.llm_model = "m";
    EXPECT_EQ(meo_translator_create(&bad, &to), MEO_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(meo_last_error_message()).find("http://"), std::string::npos) << meo_last_error_message();
  }

  // A version 3 session with the rule translator as its default; a version 1 edit-options struct.
  meo_motion* walk = load_clip("cmu-cc/002_01.bvh");
  meo_session_options so;
  ASSERT_EQ(meo_session_options_init(&so, 3), MEO_OK);
  so.infiller = "spline";
  so.translator = rules;
  meo_session* s = nullptr;
  ASSERT_EQ(meo_session_create(&s, walk, &so), MEO_OK) << meo_last_error_message();
  meo_translator_free(rules);  // the session keeps its own reference
  int32_t index = -1;
  ASSERT_EQ(meo_session_edit_text(&index, s, "kick higher", nullptr, nullptr), MEO_OK) << meo_last_error_message();
  EXPECT_EQ(index, 1);
  struct edit_v1 {
    unsigned int version;
    const char *translator, *llm_base_url, *llm_model, *llm_api_key;
    double llm_temperature, llm_timeout_seconds, llm_deadline_seconds;
    meo_cancel_fn cancel;
    void* cancel_user_data;
  } v1 = {1, "rules", nullptr, nullptr, nullptr, 0.2, 60, 180, nullptr, nullptr};
  ASSERT_EQ(meo_session_edit_text(&index, s, "raise your right hand", nullptr,
                                  reinterpret_cast<const meo_edit_options*>(&v1)),
            MEO_OK)
      << meo_last_error_message();
  EXPECT_EQ(index, 2);
  const std::string report = report_of(s, 2);
  EXPECT_NE(report.find("\"infiller\": \"spline\""), std::string::npos) << report;
  // The infill that ran is the one asked for: nothing stands in silently, so there is no fallback field.
  EXPECT_EQ(report.find("infiller_fallback"), std::string::npos) << report;
  meo_edit_options eo;
  EXPECT_EQ(meo_edit_options_init(&eo, 1), MEO_OK);
  EXPECT_EQ(eo.version, 1u);
  EXPECT_EQ(meo_edit_options_init(&eo, 5), MEO_ERROR_UNSUPPORTED);
  eo.version = 5;
  EXPECT_EQ(meo_session_edit_text(&index, s, "kick higher", nullptr, &eo), MEO_ERROR_UNSUPPORTED);
  meo_session_free(s);
  so.version = 4;
  EXPECT_EQ(meo_session_create(&s, walk, &so), MEO_ERROR_UNSUPPORTED);
  ASSERT_EQ(meo_session_options_init(&so, 2), MEO_OK);  // the Python binding's version
  so.infiller = "spline";
  ASSERT_EQ(meo_session_create(&s, walk, &so), MEO_OK) << meo_last_error_message();
  meo_session_free(s);
  meo_motion_free(walk);
  EXPECT_STREQ(meo_status_name(MEO_ERROR_CANCELLED), "MEO_ERROR_CANCELLED");
}

// Run with MEO_MODULE_DIR at a folder without libmeo_diffusion.so / libmeo_llm.so (or with a stale
// one) and MEO_TEST_MISSING_MODULE set to the word the error must contain.
TEST(MissingModule, AutoFallsBackAndSaysWhyDiffusionFailsClearly) {
  if (!missing_module_run()) GTEST_SKIP() << "needs MEO_TEST_MISSING_MODULE and MEO_MODULE_DIR";
  const std::string word = std::getenv("MEO_TEST_MISSING_MODULE");
  meo_motion* walk = load_clip("cmu-cc/002_01.bvh");
  meo_session* s = nullptr;
  meo_session_options o;
  meo_session_options_init(&o, MEO_SESSION_OPTIONS_VERSION);
  o.infiller = "diffusion";
  EXPECT_EQ(meo_session_create(&s, walk, &o), MEO_ERROR_UNSUPPORTED);
  std::string message = meo_last_error_message();
  EXPECT_NE(message.find("libmeo_diffusion.so"), std::string::npos) << message;
  EXPECT_NE(message.find(word), std::string::npos) << message;
  meo_model* model = nullptr;
  EXPECT_EQ(meo_model_load(&model, MEO_TEST_MODEL_DIR), MEO_ERROR_UNSUPPORTED);
  EXPECT_EQ(model, nullptr);
  o.infiller = "auto";
  ASSERT_EQ(meo_session_create(&s, walk, &o), MEO_OK) << meo_last_error_message();
  int32_t index = -1;
  ASSERT_EQ(meo_session_run(&index, s, kKickHigher, nullptr), MEO_OK) << meo_last_error_message();
  const std::string report = report_of(s, index);
  // "auto" is the spline (docs/BENCHMARKS.md, "In-betweening"): it needs no module and reports no fallback.
  EXPECT_NE(report.find("\"infiller\": \"spline\""), std::string::npos) << report;
  EXPECT_EQ(report.find("libmeo_diffusion.so"), std::string::npos) << report;
  meo_session_free(s);
  meo_translator_options to;
  meo_translator_options_init(&to, MEO_TRANSLATOR_OPTIONS_VERSION);
  to.kind = "llm";
  to.llm_base_url = "http://127.0.0.1:9";
  to.llm_model = "m";
  meo_translator* t = nullptr;
  EXPECT_EQ(meo_translator_create(&t, &to), MEO_ERROR_UNSUPPORTED);
  EXPECT_NE(std::string(meo_last_error_message()).find("libmeo_llm.so"), std::string::npos) << meo_last_error_message();
  meo_motion_free(walk);
}

}  // namespace
