// meo edit IN.bvh "instruction" [--context "..."] -o OUT.bvh [--report R.json] [--canonical]
#include <cstdio>

#include "cli_common.hpp"
#include "session_setup.hpp"

namespace meo::cli {

int cmd_edit(int argc, char** argv) {
  Args args;
  std::vector<std::string> valued = kSessionOptions;
  valued.insert(valued.end(), {"output", "report", "context"});
  valued.insert(valued.end(), kTranslatorOptions.begin(), kTranslatorOptions.end());
  if (!parse_args(argc, argv, {"canonical", "quiet", "llm"}, valued, &args)) return 2;
  if (args.positional.size() != 2 || !args.has("output")) {
    std::fprintf(stderr,
                 "usage: meo edit IN.bvh \"INSTRUCTION\" -o OUT.bvh [--context \"a person kicks with the right leg\"]\n"
                 "                [--report REPORT.json] [--canonical] [--playhead F] [--start S] [--end S]\n"
                 "                [--llm [--llm-url URL] [--llm-model NAME]]\n"
                 "                [--animation NAME|N] [--skin NAME|N] [--sample-fps N] [--template T.glb]\n"
                 "  IN: .bvh, .gltf, .glb or .fbx; OUT: .bvh, .gltf or .glb (the format follows the extension)\n");
    return 2;
  }
  auto session = open_session(args.positional[0], args);
  if (!session) return 1;
  auto translator = make_translator(args);
  if (!translator) return 2;
  auto report = session->edit(args.positional[1], *translator, args.get("context"));
  if (!report.ok()) {
    std::fprintf(stderr, "meo: %s\n", report.status().message().c_str());
    return 1;
  }
  return finish_edit(*session, *report, args, true);
}

}  // namespace meo::cli
