// meo doctor [--rig MAP.json]: what this meo found and what is missing, with the fix for each
// (docs/INSTALL.md, "meo doctor"). Each part is one line, "found" or "missing" (or "broken": there
// but refused), then the fix. The modules are probed through the loaders edits use
// (docs/ARCHITECTURE.md, "Modules"), so "found" means this program can load them. Exit status: 0,
// or 1 when a part is there but cannot be used (a module or library that does not load, a model
// that does not read, a rig map that lacks a required joint).
#include <dlfcn.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "cli_module.hpp"
#include "commands.hpp"
#include "meo/core/io/fbx_module.hpp"
#include "meo/core/module_loader.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "meo/core/rig/rig_map.hpp"
#include "meo/diffusion/diffusion_module.hpp"
#include "meo/llm/llm_module.hpp"
#include "meo/llm/rule_translator.hpp"
#include "meo/meo_common.h"

namespace meo::cli {
namespace {

struct Report {
  int broken = 0;
  int missing = 0;
};

void found(const char* part, const std::string& detail) { std::printf("found    %-17s %s\n", part, detail.c_str()); }

void missing(Report* r, const char* part, const std::string& detail, const std::string& fix) {
  ++r->missing;
  std::printf("missing  %-17s %s\n         %-17s fix: %s\n", part, detail.c_str(), "", fix.c_str());
}

void broken(Report* r, const char* part, const std::string& detail, const std::string& fix) {
  ++r->broken;
  std::printf("broken   %-17s %s\n         %-17s fix: %s\n", part, detail.c_str(), "", fix.c_str());
}

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? v : "";
}

bool executable(const std::string& path) { return !path.empty() && ::access(path.c_str(), X_OK) == 0; }

// `name` on $PATH (the first folder holding an executable of that name), or "".
std::string on_path(const std::string& name) {
  const std::string path = env("PATH");
  size_t start = 0;
  while (start <= path.size()) {
    size_t end = path.find(':', start);
    if (end == std::string::npos) end = path.size();
    const std::string dir = end > start ? path.substr(start, end - start) : ".";
    if (executable(dir + "/" + name)) return dir + "/" + name;
    start = end + 1;
  }
  return "";
}

// The first module search folder holding `file` (meo/core/module_loader.hpp), or "".
std::string module_path(const std::string& file) {
  for (const std::string& dir : module_search_dirs()) {
    const std::string path = dir + "/" + file;
    if (::access(path.c_str(), R_OK) != 0) continue;
    char* real = ::realpath(dir.c_str(), nullptr);  // the folder without "bin/..", the file by its own name
    const std::string shown = real != nullptr ? std::string(real) + "/" + file : path;
    std::free(real);
    return shown;
  }
  return "";
}

std::string search_dirs_text() {
  std::string out;
  for (const std::string& dir : module_search_dirs()) out += (out.empty() ? "" : ", ") + dir;
  return out;
}

const char* const kRebuild = "configure again and build (cmake -S . -B build && cmake --build build)";

// libmeo.so, the library C, Python, C# and Blender hosts load: beside the modules, else where the
// dynamic loader finds it. Its run-time version must be this program's.
void check_library(Report* r) {
  std::string path = module_path("libmeo.so");
  void* handle = dlopen(path.empty() ? "libmeo.so" : path.c_str(), RTLD_LAZY | RTLD_LOCAL);
  if (handle == nullptr) {
    missing(r, "libmeo.so", "not found in " + search_dirs_text() + " nor by the dynamic loader",
            std::string("build it (cmake --build build --target meo), or point hosts at it with MEO_LIBRARY"));
    return;
  }
  using VersionFn = const char* (*)();
  auto version = reinterpret_cast<VersionFn>(dlsym(handle, "meo_version"));
  const std::string v = version != nullptr ? version() : "";
  if (path.empty()) path = "libmeo.so (found by the dynamic loader)";
  if (v != MEO_VERSION_STRING) {
    broken(r, "libmeo.so", path + " is version '" + v + "', this meo is " + MEO_VERSION_STRING,
           std::string("use the library of the same build; ") + kRebuild);
    return;
  }
  found("libmeo.so", path + " (meo " + v + ")");
}

struct ModuleProbe {
  const char* part;
  const char* file;
  const char* needed_for;
  const char* package;  // the Debian package the module links
  Status (*load)();
};

Status load_fbx() { return fbx::fbx_module().status(); }
Status load_llm() { return llm::llm_module().status(); }
Status load_diffusion() { return diffusion::diffusion_module().status(); }
Status load_render() { return open_cli_module("libmeo_cli_render.so"); }
Status load_web() { return open_cli_module("libmeo_cli_web.so"); }
Status load_chat() { return open_cli_module("libmeo_cli_chat.so"); }

const ModuleProbe kModules[] = {
    {"FBX module", "libmeo_fbx.so", "reading .fbx files", "libassimp-dev", load_fbx},
    {"LLM module", "libmeo_llm.so", "--llm, an OpenAI-compatible endpoint", "libcurl4-openssl-dev", load_llm},
    {"diffusion module", "libmeo_diffusion.so", "--infiller diffusion and meo train", "libtorch-dev", load_diffusion},
    {"render module", "libmeo_cli_render.so", "meo render", "libcairo2-dev", load_render},
    {"web module", "libmeo_cli_web.so", "meo view and meo serve", "libcpp-httplib-dev", load_web},
    {"chat module", "libmeo_cli_chat.so", "meo chat", "libedit-dev", load_chat},
};

void check_module(Report* r, const ModuleProbe& m) {
  const std::string path = module_path(m.file);
  if (path.empty()) {
#ifdef MEO_CLI_MODULES_ON_REQUEST
    // A build that compiles the program alone (scripts/demo.sh): the module may just not be built yet.
    const std::string built_alone =
        "this build compiles the program alone (MEO_CLI_BUILDS_MODULES=OFF, as "
        "scripts/demo.sh configures it): cmake --build build builds every module whose "
        "packages are present; else ";
#else
    const std::string built_alone;
#endif
    missing(r, m.part, std::string(m.file) + " not in " + search_dirs_text() + "; needed for " + m.needed_for,
            built_alone + "install " + m.package + " (scripts/setup.sh), " + kRebuild +
                "; or set MEO_MODULE_DIR to the folder holding it");
    return;
  }
  const Status s = m.load();
  if (!s.ok()) {
    broken(r, m.part, s.message(), std::string("use the module of the same build; ") + kRebuild);
    return;
  }
  found(m.part, path + ": for " + m.needed_for);
}

// The diffusion model (--infiller diffusion), read through the module; "auto" needs none.
void check_model(Report* r) {
  auto module = diffusion::diffusion_module();
  const char* fix =
      "set MEO_MODEL_DIR to a folder holding root.pt, root.json, body.pt and body.json (the source "
      "tree's models/, or share/meo/models of an install)";
  if (!module.ok()) {
    missing(r, "diffusion model", "not looked for: the diffusion module is missing (above)", fix);
    return;
  }
  const std::string dir = (*module)->default_model_dir();
  if (dir.empty()) {
    missing(r, "diffusion model", "no model in $MEO_MODEL_DIR, share/meo/models or the source tree's models/", fix);
    return;
  }
  auto model = (*module)->shared_model(dir);
  if (!model.ok()) {
    broken(r, "diffusion model", model.status().message(), fix);
    return;
  }
  found("diffusion model", dir + " (--infiller diffusion; the default, auto, is the spline and needs none)");
}

// The built-in rig maps and the joints a JSON rig map must name; with --rig, that map's gaps.
void check_rig_maps(Report* r, const std::string& map_path) {
  std::string names;
  for (const RigMap& m : builtin_rig_maps()) names += (names.empty() ? "" : ", ") + m.name;
  found("rig maps", "built in: " + names + " (detected from joint names; docs/RIGS.md)");
  std::string required;
  for (int c : required_canonical_joints())
    required += (required.empty() ? "" : ", ") + std::string(canonical::kNames[c]);
  std::printf("         %-17s a JSON rig map (--rig MAP.json) must name every one of: %s\n", "", required.c_str());
  if (map_path.empty()) return;
  auto map = read_rig_map_json(map_path);
  if (!map.ok()) {
    broken(r, "rig map", map.status().message(), "see docs/RIGS.md, \"A JSON rig map\"");
    return;
  }
  std::string lacking;
  for (int c : required_canonical_joints()) {
    if (map->candidates[static_cast<size_t>(c)].empty())
      lacking += (lacking.empty() ? "" : ", ") + std::string(canonical::kNames[c]);
  }
  if (!lacking.empty()) {
    broken(r, "rig map", map_path + " names no joint for " + lacking,
           "add them: a rig map replaces detection, so it must name every required joint (docs/RIGS.md)");
    return;
  }
  found("rig map", map_path + " ('" + map->name + "', every required joint named)");
}

// The host of a URL for display: the user name, path and query are left out (they may hold secrets).
std::string url_host_only(const std::string& url) {
  const size_t scheme = url.find("://");
  if (scheme == std::string::npos) return "(not a URL)";
  std::string rest = url.substr(scheme + 3);
  rest = rest.substr(0, rest.find_first_of("/?#"));
  const size_t at = rest.rfind('@');
  if (at != std::string::npos) rest = rest.substr(at + 1);
  return url.substr(0, scheme) + "://" + rest;
}

// The LLM settings --llm reads from the environment (docs/NATURAL_LANGUAGE.md, "The LLM translator").
void check_llm_settings(Report* r) {
  const std::string url = env("MEO_LLM_BASE_URL");
  const std::string model = env("MEO_LLM_MODEL");
  const char* key = !env("MEO_LLM_API_KEY").empty()  ? "MEO_LLM_API_KEY set"
                    : !env("OPENAI_API_KEY").empty() ? "OPENAI_API_KEY set (sent to api.openai.com only)"
                                                     : "no API key set (fine for a local server)";
  if (url.empty() || model.empty()) {
    missing(r, "LLM settings",
            std::string(url.empty() ? "MEO_LLM_BASE_URL" : "MEO_LLM_MODEL") +
                " not set: --llm needs an endpoint and a model (the offline rule translator, the default, needs "
                "neither)",
            "export MEO_LLM_BASE_URL=http://127.0.0.1:8080/v1 MEO_LLM_MODEL=NAME (docs/NATURAL_LANGUAGE.md)");
    return;
  }
  found("LLM settings", url_host_only(url) + ", model " + model + ", " + key);
}

// A program named by `variable` when set, else the first of `names` on $PATH; "" when none.
// The notes reader's language libraries, opened as the first note would open them.
void check_language_libraries(Report* r) {
  const llm::LanguageLibraries l = llm::probe_language_libraries();
  const std::string off = env("MEO_NLP") == "off" ? " (MEO_NLP=off turns them off)" : "";
  const char* needed = "reading notes: misspellings, inflections and words outside meo's lists";
  const auto check = [&](const char* part, bool ok, const std::string& what, const char* package) {
    if (ok) {
      found(part, what + ": for " + needed);
    } else {
      missing(r, part, what + " not loaded" + off + "; needed for " + needed + " (without it that piece is left out)",
              std::string("apt-get install ") + package + " (scripts/setup.sh)");
    }
  };
  check("hunspell", l.hunspell, "libhunspell-1.7.so.0 with the en_US dictionary", "libhunspell-1.7-0 hunspell-en-us");
  check("Snowball", l.snowball, "libstemmer.so.0d (English)", "libstemmer0d");
  check("WordNet", l.wordnet, "WordNet 3.0 in /usr/share/wordnet", "wordnet-base");
}

std::string find_program(const char* variable, const std::vector<std::string>& names) {
  if (!env(variable).empty()) return executable(env(variable)) ? env(variable) : "";
  for (const std::string& n : names) {
    if (!on_path(n).empty()) return on_path(n);
  }
  return "";
}

void check_host(Report* r, const char* part, const char* variable, const std::vector<std::string>& names,
                const std::string& needed_for, const std::string& fix) {
  const std::string path = find_program(variable, names);
  if (path.empty()) {
    const std::string where = env(variable).empty() ? std::string("not on PATH and ") + variable + " not set"
                                                    : std::string(variable) + "=" + env(variable) + " is not a program";
    missing(r, part, where + "; needed for " + needed_for, fix);
    return;
  }
  found(part, path + ": for " + needed_for);
}

// The optional parts: meo view's bundled three.js and the host programs the add-on and tests use.
void check_optional(Report* r) {
  if (MEO_HAVE_THREE) {  // the build's answer (tools/CMakeLists.txt); the assets are in libmeo_cli_web.so
    found("three.js", MEO_THREE_MINIFIED ? "bundled into meo view and meo serve, minified by esbuild"
                                         : "bundled into meo view and meo serve whole (esbuild was not found when meo "
                                           "was configured: pages of 2.2 MB, not 0.6; npm ci, then configure again)");
  } else {
    missing(r, "three.js", "not bundled: meo view and meo serve refuse to run",
            "scripts/setup.sh (node and npm ci), then configure again and build (cmake -S . -B build && cmake --build "
            "build)");
  }
  check_host(r, "Blender", "MEO_BLENDER", {"blender"},
             "the Blender add-on (bindings/blender) and the tests that open meo's glTF and FBX in Blender",
             "apt-get install blender (scripts/setup.sh test), or set MEO_BLENDER to its path");
  check_host(r, "Chromium", "MEO_CHROMIUM", {"chromium", "chromium-browser"},
             "the browser tests of meo view and meo serve (the pages open in any browser)",
             "apt-get install chromium (scripts/setup.sh test), or set MEO_CHROMIUM to its path");
}

}  // namespace

int cmd_doctor(int argc, char** argv) {
  Args args;
  if (!parse_args(argc, argv, {}, {"rig"}, &args)) return 2;
  if (!args.positional.empty()) return usage_error("doctor");
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  std::printf("meo doctor: meo %s at %s\n\n", MEO_VERSION_STRING, n > 0 ? std::string(self, n).c_str() : "?");
  Report r;
  check_library(&r);
  for (const ModuleProbe& m : kModules) check_module(&r, m);
  check_model(&r);
  check_rig_maps(&r, args.get("rig"));
  check_llm_settings(&r);
  check_language_libraries(&r);
  check_optional(&r);
  std::printf(
      "\n%d missing, %d broken. meo info, convert, edit, run and query on BVH and glTF need none of the\n"
      "parts above but the rig maps; each missing part says what it is needed for.\n",
      r.missing, r.broken);
  return r.broken > 0 ? 1 : 0;
}

}  // namespace meo::cli
