// meo view SRC [EDITED ...] [--report R.json ...] -o view.html: one self-contained HTML page (three.js
// bundled in, docs/WEB_EDITOR.md) that plays the source in grey and each edit in colour, with a
// timeline of the edit windows, keyframes and foot contacts from the edit reports.
#include <cstdio>
#include <fstream>
#include <sstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "meo/core/io/file_output.hpp"
#include "meo/core/program/program_json.hpp"
#include "meo/core/session/session.hpp"
#include "session_setup.hpp"
#include "view/assets.hpp"
#include "view/page.hpp"

namespace meo::cli {

namespace {

std::string base_name(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Every --report value, in order (parse_args keeps only the last of a repeated option).
std::vector<std::string> report_paths(int argc, char** argv) {
  std::vector<std::string> out;
  for (int i = 0; i + 1 < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--report") out.push_back(argv[++i]);
  }
  return out;
}

// A report file of at most 16 MiB, parsed; prints errors.
bool read_report(const std::string& path, nlohmann::json* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "meo: cannot open report %s\n", path.c_str());
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (ss.str().size() > (16u << 20)) {
    std::fprintf(stderr, "meo: report %s is over 16 MiB\n", path.c_str());
    return false;
  }
  *out = nlohmann::json::parse(ss.str(), nullptr, false);
  if (out->is_discarded() || !out->is_object() || out->value("format", "") != "meo-edit-report") {
    std::fprintf(stderr, "meo: %s is not an edit report (JSON with \"format\": \"meo-edit-report\")\n", path.c_str());
    return false;
  }
  return true;
}

int view_main(int argc, char** argv);

}  // namespace

// A report whose fields have the wrong types makes nlohmann throw: that is a bad input file, said as such.
int cmd_view(int argc, char** argv) {
  try {
    return view_main(argc, argv);
  } catch (const nlohmann::json::exception& e) {
    std::fprintf(stderr, "meo: a --report file is not a valid edit report: %s\n", e.what());
    return 1;
  }
}

namespace {

// The EDITED files, read and retargeted into `edited` (which the views point into), one view each
// labelled from its report when there are reports. 0, or the exit code.
int add_edited_files(const Args& args, const std::vector<std::string>& reports,
                     const std::vector<nlohmann::json>& report_json, std::vector<Motion>* edited,
                     std::vector<view::ViewMotion>* motions) {
  MotionReadOptions ro;
  if (!read_options(args, &ro)) return 2;
  edited->reserve(args.positional.size() - 1);
  for (size_t i = 1; i < args.positional.size(); ++i) {
    Motion m;
    if (!load_motion(args.positional[i], ro, &m)) return 1;
    if (!trim_option(args, &m)) return 1;
    Retargeted r;
    if (!retarget(m, args, &r)) return 1;
    edited->push_back(std::move(r.motion));
  }
  for (size_t i = 0; i < edited->size(); ++i) {
    view::ViewMotion v;
    v.name = base_name(args.positional[i + 1]);
    v.motion = &(*edited)[i];
    v.loaded_from = 0;
    if (!report_json.empty()) {
      const nlohmann::json& r = report_json[i];
      v.label = r.value("instruction", "");
      if (v.label.empty()) v.label = base_name(reports[i]);
      v.report_json = r.dump();
      v.source_times = view::time_map_from_report(r, (*edited)[i].frame_count(), (*edited)[i].fps());
    } else {
      v.label = "edit " + std::to_string(i + 1);
    }
    motions->push_back(std::move(v));
  }
  return 0;
}

// --report alone: each report's program run again on SRC (its load must be motion_0), one view per
// resulting motion of the session. 0, or the exit code.
int add_rerun_reports(const std::vector<std::string>& reports, const std::vector<nlohmann::json>& report_json,
                      Session* session, std::vector<view::ViewMotion>* motions) {
  for (size_t i = 0; i < report_json.size(); ++i) {
    auto program = program::parse_any(report_json[i].value("program", ""));
    if (!program.ok()) {
      std::fprintf(stderr, "meo: %s: its program: %s\n", reports[i].c_str(), program.status().message().c_str());
      return 1;
    }
    if (program->load != "motion_0") {
      std::fprintf(stderr,
                   "meo: %s: its program loads %s; with --report alone each must load motion_0 (give the "
                   "edited BVH files too)\n",
                   reports[i].c_str(), program->load.c_str());
      return 1;
    }
    program->save = session->next_name();
    const std::string instruction = report_json[i].value("instruction", "");
    auto r = session->run(*program, instruction);
    if (!r.ok()) {
      std::fprintf(stderr, "meo: %s: %s\n", reports[i].c_str(), r.status().message().c_str());
      return 1;
    }
  }
  for (int i = 1; i < session->motion_count(); ++i) {
    const SessionEntry& e = session->entry(i);
    view::ViewMotion v;
    v.name = "motion_" + std::to_string(i);
    v.label = e.instruction.empty() ? base_name(reports[static_cast<size_t>(i - 1)]) : e.instruction;
    v.motion = &e.motion;  // the session is not changed from here on, so the entry stays put
    v.source_times = e.source_times;
    v.loaded_from = 0;
    if (e.report) v.report_json = report_to_json(*e.report, -1);
    motions->push_back(std::move(v));
  }
  return 0;
}

// The page of the motions, written to --output.
int write_page(const Args& args, const std::vector<view::ViewMotion>& motions) {
  nlohmann::json data = {{"format", "meo-view"}, {"version", 1}, {"skeleton", view::skeleton_json()}};
  data["title"] = args.get("title", base_name(args.positional[0]));
  data["motions"] = nlohmann::json::array();
  for (const view::ViewMotion& m : motions) data["motions"].push_back(view::motion_json(m));
  auto page = view::make_page(data["title"].get<std::string>() + " - meo view", "view", data);
  if (!page.ok()) {
    std::fprintf(stderr, "meo: %s\n", page.status().message().c_str());
    return 1;
  }
  const Status s = write_file_atomic(args.get("output"), *page);
  if (!s.ok()) {
    std::fprintf(stderr, "meo: %s\n", s.message().c_str());
    return 1;
  }
  std::printf("wrote %s (%zu motions, %.1f MB)\n", args.get("output").c_str(), motions.size(), page->size() / 1e6);
  return 0;
}

int view_main(int argc, char** argv) {
  Args args;
  std::vector<std::string> valued = session_options();
  valued.insert(valued.end(), {"output", "report", "title"});
  if (!parse_args(argc, argv, {}, valued, &args)) return 2;
  const std::vector<std::string> reports = report_paths(argc, argv);
  if (args.positional.empty() || !args.has("output") ||
      (args.positional.size() > 1 && !reports.empty() && reports.size() != args.positional.size() - 1)) {
    return usage_error("view");
  }
  if (!view::kHaveThree) {
    std::fprintf(stderr,
                 "meo: meo view needs three.js, which was not bundled: node_modules/three was not found when "
                 "meo was configured (run `npm ci` in the source tree, then reconfigure and rebuild)\n");
    return 1;
  }
  std::vector<nlohmann::json> report_json;
  for (const std::string& r : reports) {
    nlohmann::json j;
    if (!read_report(r, &j)) return 1;
    report_json.push_back(std::move(j));
  }
  auto session = open_session(args.positional[0], args);
  if (!session) return 1;
  // Every report's result is shown, so none may be dropped for the memory budget (docs/LIMITS.md).
  session->set_memory_budget(0);
  std::vector<Motion> edited;  // canonical motions of the EDITED files
  std::vector<view::ViewMotion> motions;
  view::ViewMotion src;
  src.name = base_name(args.positional[0]);
  src.label = "the source";
  motions.push_back(src);
  const int rc = args.positional.size() > 1 ? add_edited_files(args, reports, report_json, &edited, &motions)
                                            : add_rerun_reports(reports, report_json, &*session, &motions);
  if (rc != 0) return rc;
  motions[0].motion = &session->motion(0);
  return write_page(args, motions);
}

}  // namespace

}  // namespace meo::cli
