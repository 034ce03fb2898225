// meo edit IN.bvh "instruction" [--context "..."] -o OUT.bvh [--report R.json] [--canonical]
#include <cstdio>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "session_setup.hpp"

namespace meo::cli {

int cmd_edit(int argc, char** argv) {
  Args args;
  std::vector<std::string> valued = session_options();
  valued.insert(valued.end(), {"output", "report", "context"});
  valued.insert(valued.end(), translator_options().begin(), translator_options().end());
  if (!parse_args(argc, argv, {"canonical", "quiet", "llm"}, valued, &args)) return 2;
  if (!args.has("output") && args.positional.size() >= 2) {
    // One line naming the fix (docs/ARCHITECTURE.md, "The command line"): a positional output
    // file, a missing one, or an unquoted instruction.
    const std::string& last = args.positional.back();
    const auto ends = [&](const char* ext) {
      const std::string e(ext);
      return last.size() > e.size() && last.compare(last.size() - e.size(), e.size(), e) == 0;
    };
    if (args.positional.size() == 3 && (ends(".bvh") || ends(".glb") || ends(".gltf"))) {
      std::fprintf(stderr, "meo edit: the output file needs -o: meo edit %s \"%s\" -o %s\n", args.positional[0].c_str(),
                   args.positional[1].c_str(), last.c_str());
    } else if (args.positional.size() == 2) {
      std::fprintf(stderr, "meo edit: no output file: add -o OUT.bvh (or OUT.glb, OUT.gltf)\n");
    } else {
      std::fprintf(stderr,
                   "meo edit: the instruction is one argument: quote it (\"raise your right arm\") "
                   "and name the output with -o OUT.bvh\n");
    }
    return 2;
  }
  if (args.positional.size() != 2 || !args.has("output")) {
    return usage_error("edit");
  }
  auto session = open_session(args.positional[0], args);
  if (!session) return 1;
  auto translator = make_translator(args);
  if (!translator) return 2;
  auto report = session->edit(args.positional[1], *translator, args.get("context"));
  if (!report.ok()) {
    // A question is for the user (stdout), an error for stderr; neither writes anything.
    if (report.status().code() == StatusCode::kQuestion) {
      std::printf("%s\n", edit_failure_text(report.status()).c_str());
    } else {
      std::fprintf(stderr, "meo: %s\n", report.status().message().c_str());
    }
    return 1;
  }
  return finish_edit(*session, *report, args, true);
}

}  // namespace meo::cli
