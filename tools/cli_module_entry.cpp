// The entry point of each CLI module (cli_module.hpp, docs/ARCHITECTURE.md, "The command line"): the
// build compiles this file into libmeo_cli_render.so, libmeo_cli_web.so and libmeo_cli_chat.so,
// with MEO_CLI_RENDER, MEO_CLI_WEB or MEO_CLI_CHAT saying which commands it holds.
#include <cstdio>
#include <cstring>

#include "cli_module.hpp"

namespace meo::cli {
int cmd_render(int argc, char** argv);
int cmd_view(int argc, char** argv);
int cmd_serve(int argc, char** argv);
int cmd_chat(int argc, char** argv);

namespace {

int run(const char* command, int argc, char** argv) {
#ifdef MEO_CLI_RENDER
  if (std::strcmp(command, "render") == 0) return cmd_render(argc, argv);
#endif
#ifdef MEO_CLI_WEB
  if (std::strcmp(command, "view") == 0) return cmd_view(argc, argv);
  if (std::strcmp(command, "serve") == 0) return cmd_serve(argc, argv);
#endif
#ifdef MEO_CLI_CHAT
  if (std::strcmp(command, "chat") == 0) return cmd_chat(argc, argv);
#endif
  std::fprintf(stderr, "meo: this CLI module has no command '%s'\n", command);
  return 2;
}

const CliModule kModule = {MEO_CLI_MODULE_ABI, run};

}  // namespace
}  // namespace meo::cli

extern "C" __attribute__((visibility("default"))) const meo::cli::CliModule* meo_cli_module_v1(void) {
  return &meo::cli::kModule;
}
