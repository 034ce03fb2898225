// The session C ABI on a real clip: run programs, read motions back on the user's rig and on the
// canonical body, reports and programs as strings, queries, and errors that name the problem.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "manifest.hpp"
#include "meo/meo.h"

namespace {

const char* kKickHigher =
    "def edit():\n"
    "    load_motion(\"motion_0\")\n"
    "    do_translate(\"left_foot\", \"up\", when_joint(\"left_foot\", \"highest\"))\n"
    "    save_motion(\"motion_1\")\n";

meo_motion* load_walk() {
  meo_motion* m = nullptr;
  EXPECT_EQ(meo_motion_load(&m, meo::test::mocap_file("cmu-cc/002_01.bvh").c_str(), nullptr), MEO_OK)
      << meo_last_error_message();
  return m;
}

TEST(SessionCApi, RunReadBackReportQuery) {
  meo_motion* walk = load_walk();
  meo_session* s = nullptr;
  ASSERT_EQ(meo_session_create(&s, walk, nullptr), MEO_OK) << meo_last_error_message();
  EXPECT_EQ(meo_session_motion_count(s), 1);
  int32_t index = -1;
  ASSERT_EQ(meo_session_run(&index, s, kKickHigher, "lift the left foot higher"), MEO_OK) << meo_last_error_message();
  EXPECT_EQ(index, 1);
  EXPECT_EQ(meo_session_motion_count(s), 2);

  meo_motion* on_rig = nullptr;
  ASSERT_EQ(meo_session_motion(&on_rig, s, 1, 1), MEO_OK);
  EXPECT_EQ(meo_motion_joint_count(on_rig), meo_motion_joint_count(walk));
  EXPECT_EQ(meo_motion_frame_count(on_rig), meo_motion_frame_count(walk));
  meo_motion* canonical = nullptr;
  ASSERT_EQ(meo_session_motion(&canonical, s, 1, 0), MEO_OK);
  EXPECT_EQ(meo_motion_joint_count(canonical), 22);

  char* report = nullptr;
  ASSERT_EQ(meo_session_report_json(&report, s, 1), MEO_OK);
  const std::string r = report;
  EXPECT_NE(r.find("\"meo-edit-report\""), std::string::npos);
  EXPECT_NE(r.find("\"instruction\": \"lift the left foot higher\""), std::string::npos) << r;
  EXPECT_NE(r.find("\"passed\": true"), std::string::npos) << r;
  meo_string_free(report);
  char* program = nullptr;
  ASSERT_EQ(meo_session_program(&program, s, 1), MEO_OK);
  EXPECT_NE(std::string(program).find("do_translate(\"left_foot\", \"up\""), std::string::npos);
  meo_string_free(program);

  int32_t frame = -1;
  ASSERT_EQ(meo_session_query(&frame, s, 0, "left_foot", "highest", 0), MEO_OK);
  EXPECT_GE(frame, 0);
  EXPECT_LT(frame, meo_motion_frame_count(walk));
  int32_t pairs[64];
  int32_t count = 0;
  ASSERT_EQ(meo_session_contacts(pairs, 64, &count, s, 0, "right_foot"), MEO_OK);
  EXPECT_GE(count, 2);
  EXPECT_LE(pairs[0], pairs[1]);
  EXPECT_EQ(meo_session_contacts(pairs, 1, &count, s, 0, "right_foot"), MEO_ERROR_OUT_OF_RANGE);
  EXPECT_GE(count, 2);  // the count is reported even when the runs do not fit

  meo_motion_free(on_rig);
  meo_motion_free(canonical);
  meo_session_free(s);
  meo_motion_free(walk);
}

TEST(SessionCApi, ErrorsLeaveTheSessionUnchanged) {
  meo_motion* walk = load_walk();
  meo_session* s = nullptr;
  ASSERT_EQ(meo_session_create(&s, walk, nullptr), MEO_OK);
  EXPECT_EQ(meo_session_run(nullptr, s, "def edit():\n    import os\n", nullptr), MEO_ERROR_PARSE);
  EXPECT_NE(std::string(meo_last_error_message()).find("imports are not allowed"), std::string::npos);
  EXPECT_EQ(meo_session_run(nullptr, s,
                            "def edit():\n    load_motion(\"motion_0\")\n    do_rotate(\"left_hand\", \"flex\", "
                            "at_frame(0))\n    save_motion(\"motion_1\")\n",
                            nullptr),
            MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(meo_last_error_message()).find("left_hand cannot be rotated"), std::string::npos);
  EXPECT_EQ(meo_session_run(nullptr, s, nullptr, nullptr), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(meo_session_motion_count(s), 1);
  meo_motion* m = nullptr;
  EXPECT_EQ(meo_session_motion(&m, s, 3, 1), MEO_ERROR_OUT_OF_RANGE);
  EXPECT_EQ(m, nullptr);
  char* report = nullptr;
  EXPECT_EQ(meo_session_report_json(&report, s, 0), MEO_ERROR_OUT_OF_RANGE);  // motion_0 has no edit
  int32_t frame = 0;
  EXPECT_EQ(meo_session_query(&frame, s, 0, "left_pinky", "highest", 0), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(meo_session_set_playhead(s, -1), MEO_ERROR_INVALID_ARGUMENT);
  meo_session_options o;
  EXPECT_EQ(meo_session_options_init(&o, 99), MEO_ERROR_UNSUPPORTED);
  ASSERT_EQ(meo_session_options_init(&o, MEO_SESSION_OPTIONS_VERSION), MEO_OK);
  o.window_seconds = -1;
  meo_session* bad = nullptr;
  EXPECT_EQ(meo_session_create(&bad, walk, &o), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(bad, nullptr);
  meo_session_free(nullptr);
  meo_string_free(nullptr);
  meo_session_free(s);
  meo_motion_free(walk);
}

TEST(SessionCApi, EditFromPlainLanguage) {
  meo_motion* walk = load_walk();
  meo_session* s = nullptr;
  ASSERT_EQ(meo_session_create(&s, walk, nullptr), MEO_OK);
  int32_t index = -1;
  ASSERT_EQ(meo_session_edit_text(&index, s, "raise your left hand in the middle", NULL, NULL), MEO_OK)
      << meo_last_error_message();
  EXPECT_EQ(index, 1);
  char* program = nullptr;
  ASSERT_EQ(meo_session_program(&program, s, 1), MEO_OK);
  EXPECT_NE(std::string(program).find("do_translate(\"left_hand\", \"up\", at_global_moment(\"middle_of_motion\"))"),
            std::string::npos)
      << program;
  meo_string_free(program);
  ASSERT_EQ(meo_session_edit_text(&index, s, "no, the other hand", NULL, NULL), MEO_OK) << meo_last_error_message();
  EXPECT_EQ(index, 2);
  ASSERT_EQ(meo_session_edit_text(&index, s, "undo", NULL, NULL), MEO_OK);
  EXPECT_EQ(index, 3);
  EXPECT_EQ(meo_session_edit_text(&index, s, "raise your hand", NULL, NULL), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(meo_last_error_message()).find("which hand"), std::string::npos) << meo_last_error_message();
  EXPECT_EQ(meo_session_edit_text(&index, s, NULL, NULL, NULL), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(meo_session_motion_count(s), 4);
  meo_session_free(s);
  meo_motion_free(walk);
}

TEST(SessionCApi, CanonicalMotionsAndProgramNormalisation) {
  meo_motion* walk = load_walk();
  meo_motion* canonical = nullptr;
  ASSERT_EQ(meo_motion_retarget(&canonical, walk, nullptr), MEO_OK);
  meo_session* s = nullptr;
  ASSERT_EQ(meo_session_create(&s, canonical, nullptr), MEO_OK) << meo_last_error_message();
  ASSERT_EQ(meo_session_set_playhead(s, 50), MEO_OK);
  ASSERT_EQ(meo_session_run(
                nullptr, s,
                "def edit():\n    load_motion(\"motion_0\")\n    do_change_speed(\"pause\", get_current_frame())\n"
                "    save_motion(\"motion_1\")\n",
                nullptr),
            MEO_OK)
      << meo_last_error_message();
  meo_motion* out = nullptr;
  ASSERT_EQ(meo_session_motion(&out, s, 1, 1), MEO_OK);  // no source rig: canonical
  EXPECT_EQ(meo_motion_joint_count(out), 22);
  EXPECT_GT(meo_motion_frame_count(out), meo_motion_frame_count(canonical));
  char* json = nullptr;
  ASSERT_EQ(meo_program_normalize(&json, kKickHigher, 1), MEO_OK);
  char* python = nullptr;
  ASSERT_EQ(meo_program_normalize(&python, json, 0), MEO_OK);
  EXPECT_EQ(std::string(python), kKickHigher);
  meo_string_free(json);
  meo_string_free(python);
  meo_motion_free(out);
  meo_session_free(s);
  meo_motion_free(canonical);
  meo_motion_free(walk);
}

}  // namespace

namespace {

TEST(SessionCApi, InfillerChoiceAndModelErrors) {
  meo_motion* walk = load_walk();
  meo_session_options o;
  ASSERT_EQ(meo_session_options_init(&o, MEO_SESSION_OPTIONS_VERSION), MEO_OK);
  meo_session* s = nullptr;
  o.infiller = "splines";
  EXPECT_EQ(meo_session_create(&s, walk, &o), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(meo_last_error_message()).find("auto, diffusion or spline"), std::string::npos)
      << meo_last_error_message();
  // "diffusion" with no model there: a clear error naming the file, never a crash.
  o.infiller = "diffusion";
  o.model_dir = "/nonexistent/meo-models";
  const meo_status st = meo_session_create(&s, walk, &o);
#ifdef MEO_TEST_HAVE_TORCH
  EXPECT_EQ(st, MEO_ERROR_IO);
  EXPECT_NE(std::string(meo_last_error_message()).find("/nonexistent/meo-models/root.json"), std::string::npos)
      << meo_last_error_message();
#else
  EXPECT_EQ(st, MEO_ERROR_UNSUPPORTED);
#endif
  EXPECT_EQ(s, nullptr);
  // "auto" with no model: edits still work, on the spline.
  o.infiller = "auto";
  ASSERT_EQ(meo_session_create(&s, walk, &o), MEO_OK) << meo_last_error_message();
  int32_t index = -1;
  ASSERT_EQ(meo_session_run(&index, s, kKickHigher, nullptr), MEO_OK) << meo_last_error_message();
  char* report = nullptr;
  ASSERT_EQ(meo_session_report_json(&report, s, 1), MEO_OK);
  EXPECT_NE(std::string(report).find("\"infiller\": \"spline\""), std::string::npos) << report;
  meo_string_free(report);
  meo_session_free(s);
#ifdef MEO_TEST_HAVE_TORCH
  // The default ("auto") is the spline (docs/BENCHMARKS.md, "In-betweening").
  ASSERT_EQ(meo_session_create(&s, walk, nullptr), MEO_OK) << meo_last_error_message();
  ASSERT_EQ(meo_session_run(&index, s, kKickHigher, nullptr), MEO_OK) << meo_last_error_message();
  ASSERT_EQ(meo_session_report_json(&report, s, 1), MEO_OK);
  EXPECT_NE(std::string(report).find("\"infiller\": \"spline\""), std::string::npos) << report;
  meo_string_free(report);
  meo_session_free(s);
  // "diffusion" finds the shipped model (models/) and uses it.
  o.infiller = "diffusion";
  o.model_dir = nullptr;
  ASSERT_EQ(meo_session_create(&s, walk, &o), MEO_OK) << meo_last_error_message();
  ASSERT_EQ(meo_session_run(&index, s, kKickHigher, nullptr), MEO_OK) << meo_last_error_message();
  ASSERT_EQ(meo_session_report_json(&report, s, 1), MEO_OK);
  EXPECT_NE(std::string(report).find("\"infiller\": \"diffusion\""), std::string::npos) << report;
  meo_string_free(report);
  meo_session_free(s);
#endif
  // A version 1 struct (without the infill fields) is still accepted.
  struct v1 {
    unsigned int version;
    const char *rig, *rig_map_path;
    double window_seconds;
    int foot_cleanup, preserve_extrema;
  } old = {1, nullptr, nullptr, 0.75, 1, 1};
  ASSERT_EQ(meo_session_create(&s, walk, reinterpret_cast<const meo_session_options*>(&old)), MEO_OK)
      << meo_last_error_message();
  meo_session_free(s);
  meo_motion_free(walk);
}

}  // namespace

// A retimed edit's frames map back to motion 0's clock, through every edit they were made from.
TEST(SessionCApi, SourceTimesFollowRetimingThroughTheChain) {
  meo_motion* walk = load_walk();
  meo_session* s = nullptr;
  ASSERT_EQ(meo_session_create(&s, walk, nullptr), MEO_OK);
  const double fps = meo_motion_fps(walk);
  const int32_t n = meo_motion_frame_count(walk);
  auto times = [&](int32_t index) {
    int32_t count = -1;
    EXPECT_EQ(meo_session_source_times(nullptr, 0, &count, s, index), MEO_ERROR_OUT_OF_RANGE);
    std::vector<double> t(static_cast<size_t>(count));
    EXPECT_EQ(meo_session_source_times(t.data(), t.size(), &count, s, index), MEO_OK) << meo_last_error_message();
    EXPECT_EQ(count, static_cast<int32_t>(t.size()));
    return t;
  };
  const auto t0 = times(0);
  ASSERT_EQ(static_cast<int32_t>(t0.size()), n);
  for (int32_t f = 0; f < n; ++f) EXPECT_DOUBLE_EQ(t0[static_cast<size_t>(f)], f / fps);

  int32_t i1 = -1, i2 = -1;
  ASSERT_EQ(meo_session_run(&i1, s,
                            "def edit():\n    load_motion(\"motion_0\")\n    do_change_speed(\"fast\", "
                            "at_global_moment(\"start_of_motion\"), at_global_moment(\"middle_of_motion\"))\n"
                            "    save_motion(\"motion_1\")\n",
                            nullptr),
            MEO_OK)
      << meo_last_error_message();
  ASSERT_EQ(meo_session_run(&i2, s,
                            "def edit():\n    load_motion(\"motion_1\")\n    do_translate(\"right_hand\", \"up\", "
                            "at_frame(10))\n    save_motion(\"motion_2\")\n",
                            nullptr),
            MEO_OK)
      << meo_last_error_message();
  for (int32_t index : {i1, i2}) {
    meo_motion* m = nullptr;
    ASSERT_EQ(meo_session_motion(&m, s, index, 0), MEO_OK);
    const auto t = times(index);
    ASSERT_EQ(static_cast<int32_t>(t.size()), meo_motion_frame_count(m));
    EXPECT_LT(t.size(), t0.size());  // "fast" shortened the first half
    EXPECT_DOUBLE_EQ(t.front(), 0.0);
    EXPECT_NEAR(t.back(), t0.back(), 1e-6);  // it still ends on the source's last frame
    for (size_t f = 1; f < t.size(); ++f) EXPECT_GT(t[f], t[f - 1]) << f;
    // The first half plays faster than the source's clock: more source time per output frame.
    EXPECT_GT(t[t.size() / 4] - t[0], (t.size() / 4) / fps * 1.2);
    meo_motion_free(m);
  }
  // motion_2 is not retimed itself: it shows the same source times as motion_1.
  EXPECT_EQ(times(i1), times(i2));
  int32_t count = 0;
  double one = 0;
  EXPECT_EQ(meo_session_source_times(&one, 1, &count, s, i1), MEO_ERROR_OUT_OF_RANGE);
  EXPECT_NE(std::string(meo_last_error_message()).find("capacity is 1"), std::string::npos);
  EXPECT_EQ(meo_session_source_times(&one, 1, &count, s, 99), MEO_ERROR_OUT_OF_RANGE);
  EXPECT_EQ(meo_session_source_times(&one, 1, nullptr, s, 0), MEO_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(meo_session_source_times(nullptr, 5, &count, s, 0), MEO_ERROR_INVALID_ARGUMENT);
  meo_session_free(s);
  meo_motion_free(walk);
}
