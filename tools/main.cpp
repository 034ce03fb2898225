// meo: command-line front end. Each subcommand lives in its own cmd_*.cpp.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "meo/meo_common.h"

namespace meo::cli {
int cmd_info(int argc, char** argv);
int cmd_convert(int argc, char** argv);
int cmd_render(int argc, char** argv);
int cmd_run(int argc, char** argv);
int cmd_query(int argc, char** argv);
int cmd_edit(int argc, char** argv);
int cmd_chat(int argc, char** argv);
int cmd_dataset(int argc, char** argv);
}  // namespace meo::cli

namespace {

void usage(FILE* out) {
  std::fprintf(
      out,
      "meo %s: iterative motion editing\n\n"
      "usage:\n"
      "  meo info FILE [--input-fps N] [--units U] [--rig NAME|MAP.json]\n"
      "      rig, joints, frame rate, duration, body height and the canonical joints mapped\n"
      "  meo convert IN OUT [--fps N] [--canonical] [--start S] [--end S] [--input-fps N] [--units U]\n"
      "      rewrite a motion in any format (BVH <-> glTF), optionally resampled and/or mapped onto the canonical 22-joint body\n"
      "  meo render IN.bvh [EDITED.bvh] -o OUT.png [--frames N] [--start S] [--end S] [--at F,F,...]\n"
      "                [--peaks feet|hands] [--size PX] [--title T]\n"
      "      filmstrip picture, side and front views; the source in grey, a second motion in colour\n"
      "  meo run PROGRAM.py|PROGRAM.json|- IN.bvh -o OUT.bvh [--report R.json] [--canonical]\n"
      "                [--playhead F] [--start S] [--end S] [--window SECONDS]\n"
      "      run an MEO program on a BVH; writes the edit on the file's own rig (docs/MEO_LANGUAGE.md)\n"
      "  meo query IN.bvh --joint J --moment M [--verb] | --contacts | --important\n"
      "      the frames a program's time functions resolve to\n\n"
      "files: motions are read from .bvh, .gltf, .glb and .fbx and written as .bvh, .gltf or .glb; the\n"
      "format follows the extension. glTF/FBX input: --animation NAME|N and --skin NAME|N pick what is\n"
      "read (default the first), --sample-fps N the rate keys are resampled to (default: detected);\n"
      "glTF output: --template T.glb keeps that file's meshes, skin and materials, replacing its animation.\n"
      "common options: --input-fps N overrides a wrong header frame rate; --units m|cm|mm|inch|cmu|N\n"
      "sets metres per file unit (detected by default); --rig picks a built-in rig map (cc, daz, cmu31,\n"
      "bandai, mixamo, smpl) or reads a JSON rig map.\n"
      "edit options (run, edit, chat): --infiller auto|diffusion|spline (auto: the diffusion model in\n"
      "models/ or $MEO_MODEL_DIR when it loads, else the spline), --model-dir DIR, --steps N (DDIM steps).\n",
      MEO_VERSION_STRING);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "-h") == 0 || std::strcmp(argv[1], "--help") == 0 ||
      std::strcmp(argv[1], "help") == 0) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string cmd = argv[1];
  if (cmd == "--version" || cmd == "version") {
    std::printf("meo %s\n", MEO_VERSION_STRING);
    return 0;
  }
  if (cmd == "info") return meo::cli::cmd_info(argc - 2, argv + 2);
  if (cmd == "convert") return meo::cli::cmd_convert(argc - 2, argv + 2);
  if (cmd == "render") return meo::cli::cmd_render(argc - 2, argv + 2);
  if (cmd == "run") return meo::cli::cmd_run(argc - 2, argv + 2);
  if (cmd == "query") return meo::cli::cmd_query(argc - 2, argv + 2);
  if (cmd == "edit") return meo::cli::cmd_edit(argc - 2, argv + 2);
  if (cmd == "chat") return meo::cli::cmd_chat(argc - 2, argv + 2);
  if (cmd == "dataset") return meo::cli::cmd_dataset(argc - 2, argv + 2);
  if (cmd == "train") {
    // The trainer links libtorch, so it is a separate program next to this one.
    std::string self = argv[0];
    const size_t slash = self.find_last_of('/');
    const std::string helper = (slash == std::string::npos ? std::string() : self.substr(0, slash + 1)) + "meo-train";
    std::vector<char*> args(argv + 1, argv + argc);
    args[0] = const_cast<char*>(helper.c_str());
    args.push_back(nullptr);
    execv(helper.c_str(), args.data());
    if (slash == std::string::npos) execvp("meo-train", args.data());
    std::fprintf(stderr, "meo: cannot run %s (built only with libtorch): %s\n", helper.c_str(), std::strerror(errno));
    return 1;
  }
  std::fprintf(stderr, "meo: unknown command '%s'\n\n", cmd.c_str());
  usage(stderr);
  return 2;
}
