// meo run PROGRAM IN.bvh -o OUT.bvh [--report FILE] [--canonical] [--playhead F] [--start S] [--end S]
#include <cstdio>

#include "cli_common.hpp"
#include "commands.hpp"
#include "meo/core/engine/edit_report.hpp"
#include "meo/core/session/session.hpp"
#include "session_setup.hpp"

namespace meo::cli {

int cmd_run(int argc, char** argv) {
  Args args;
  std::vector<std::string> valued = session_options();
  valued.insert(valued.end(), {"output", "report"});
  if (!parse_args(argc, argv, {"canonical", "quiet"}, valued, &args)) return 2;
  if (args.positional.size() != 2 || !args.has("output")) {
    return usage_error("run");
  }
  auto text = read_program(args.positional[0]);
  if (!text) {
    std::fprintf(stderr, "meo: %s\n", text.status().message().c_str());
    return 1;
  }
  auto session = open_session(args.positional[1], args);
  if (!session) return 1;
  auto report = session->run(*text);
  if (!report.ok()) {
    std::fprintf(stderr, "meo: %s\n", report.status().message().c_str());
    return 1;
  }
  return finish_edit(*session, *report, args, false);
}

}  // namespace meo::cli
