// The commands of `meo` that run from a CLI module (cli_module.hpp; docs/ARCHITECTURE.md, "The
// command line"): each opens its module on first use, so that `meo edit` and the other core
// commands start without cairo, cpp-httplib, OpenSSL or libedit.
#include <cstdio>

#include "cli_module.hpp"
#include "meo/core/module_loader.hpp"

namespace meo::cli {
namespace {

int run_in_module(const char* file, const char* command, int argc, char** argv) {
  auto table = open_module(file, "meo_cli_module_v1", MEO_CLI_MODULE_ABI, /*bind_now=*/true);  // as open_cli_module
  if (!table.ok()) {
    std::fprintf(stderr, "meo %s: this command's module is missing or broken: %s\n", command,
                 table.status().message().c_str());
    return 1;
  }
  return static_cast<const CliModule*>(*table)->run(command, argc, argv);
}

}  // namespace

Status open_cli_module(const char* file) {
  return open_module(file, "meo_cli_module_v1", MEO_CLI_MODULE_ABI, /*bind_now=*/true).status();
}

int cmd_render_module(int argc, char** argv) { return run_in_module("libmeo_cli_render.so", "render", argc, argv); }
int cmd_view_module(int argc, char** argv) { return run_in_module("libmeo_cli_web.so", "view", argc, argv); }
int cmd_serve_module(int argc, char** argv) { return run_in_module("libmeo_cli_web.so", "serve", argc, argv); }
int cmd_chat_module(int argc, char** argv) { return run_in_module("libmeo_cli_chat.so", "chat", argc, argv); }

}  // namespace meo::cli
