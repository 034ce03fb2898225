// meo inbetween CLIP --from S --to S [--key S ...] [--infiller auto|diffusion|spline|residual] -o OUT
// Regenerates the frames strictly inside (from, to); frames outside and the keys are kept bit for
// bit (docs/ENGINE.md, "In-betweening").
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "meo/core/engine/inbetween.hpp"
#include "session_setup.hpp"

namespace meo::cli {
namespace {

// A number of seconds; the error names the option.
bool seconds(const std::string& option, const std::string& text, double* out) {
  char* end = nullptr;
  *out = std::strtod(text.c_str(), &end);
  if (text.empty() || end == nullptr || *end != '\0') {
    std::fprintf(stderr, "meo: --%s needs a number of seconds, got '%s'\n", option.c_str(), text.c_str());
    return false;
  }
  return true;
}

}  // namespace

int cmd_inbetween(int argc, char** argv) {
  // --key may repeat (parse_args keeps one value per option), so it is collected first.
  std::vector<std::string> key_texts;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--key") {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "meo: option --key needs a value\n");
        return 2;
      }
      key_texts.push_back(argv[++i]);
    } else if (a.rfind("--key=", 0) == 0) {
      key_texts.push_back(a.substr(6));
    } else {
      rest.push_back(argv[i]);
    }
  }
  Args args;
  const std::vector<std::string> valued =
      with_read_options({"from", "to", "output", "infiller", "model-dir", "steps", "rig", "template"});
  if (!parse_args(static_cast<int>(rest.size()), rest.data(), {"canonical", "quiet"}, valued, &args)) return 2;
  if (args.positional.size() != 1 || !args.has("output") || !args.has("from") || !args.has("to")) {
    return usage_error("inbetween");
  }
  double from = 0, to = 0;
  if (!seconds("from", args.get("from"), &from) || !seconds("to", args.get("to"), &to)) return 2;
  std::vector<double> keys;
  for (const std::string& t : key_texts) {
    size_t at = 0;
    while (at <= t.size()) {
      const size_t comma = std::min(t.find(',', at), t.size());
      double k = 0;
      if (!seconds("key", t.substr(at, comma - at), &k)) return 2;
      keys.push_back(k);
      at = comma + 1;
    }
  }
  MotionReadOptions ro;
  if (!read_options(args, &ro)) return 2;
  Motion source;
  if (!load_motion(args.positional[0], ro, &source)) return 1;
  auto gap = resolve_gap(source.fps(), source.frame_count(), from, to, keys);
  if (!gap.ok()) {
    std::fprintf(stderr, "meo: %s\n", gap.status().message().c_str());
    return 2;
  }
  Retargeted r;
  if (!retarget(source, args, &r)) return 1;
  auto infiller = make_infiller(args);
  if (!infiller) return 2;
  const auto t0 = std::chrono::steady_clock::now();
  Motion canonical_out;
  auto out = inbetween_source(source, r.motion, r.binding, *gap, *infiller, &canonical_out);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!out.ok()) {
    std::fprintf(stderr, "meo: %s\n", out.status().message().c_str());
    return 1;
  }
  if (!save_motion(args.has("canonical") ? canonical_out : *out, args.get("output"), args)) return 1;
  if (!args.has("quiet")) {
    std::printf("inbetween: frames %d-%d regenerated (%d keys kept) by the %s infill in %.1f ms\n", gap->from + 1,
                gap->to - 1, static_cast<int>(gap->keys.size()), infiller->name(), ms);
  }
  std::printf("wrote %s (%d frames)\n", args.get("output").c_str(), out->frame_count());
  return 0;
}

}  // namespace meo::cli
