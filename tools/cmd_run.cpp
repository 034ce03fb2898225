// meo run PROGRAM IN.bvh -o OUT.bvh [--report FILE] [--canonical] [--playhead F] [--start S] [--end S]
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "meo/core/bvh/bvh_writer.hpp"
#include "meo/core/engine/edit_report.hpp"
#include "meo/core/resample.hpp"
#include "meo/core/session/session.hpp"
#include "session_setup.hpp"

namespace meo::cli {

namespace {

bool read_text(const std::string& path, std::string* out) {
  if (path == "-") {
    std::stringstream ss;
    ss << std::cin.rdbuf();
    *out = ss.str();
    return true;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "meo: cannot open program '%s'\n", path.c_str());
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  *out = ss.str();
  return true;
}

}  // namespace

int cmd_run(int argc, char** argv) {
  Args args;
  std::vector<std::string> valued = kSessionOptions;
  valued.insert(valued.end(), {"output", "report"});
  if (!parse_args(argc, argv, {"canonical", "quiet"}, valued, &args)) return 2;
  if (args.positional.size() != 2 || !args.has("output")) {
    std::fprintf(stderr,
                 "usage: meo run PROGRAM.py|PROGRAM.json|- IN.bvh -o OUT.bvh [--report REPORT.json] [--canonical]\n"
                 "               [--playhead FRAME] [--start S] [--end S] [--window SECONDS]\n");
    return 2;
  }
  std::string text;
  if (!read_text(args.positional[0], &text)) return 1;
  auto session = open_session(args.positional[1], args);
  if (!session) return 1;
  auto report = session->run(text);
  if (!report.ok()) {
    std::fprintf(stderr, "meo: %s\n", report.status().message().c_str());
    return 1;
  }
  return finish_edit(*session, *report, args, false);
}

}  // namespace meo::cli
