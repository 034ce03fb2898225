// meo render IN [EDITED] -o out.png
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "meo/core/fk.hpp"
#include "render/filmstrip.hpp"

namespace meo::cli {

namespace {

std::string base_name(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Frames where the feet (or hands) are highest: the `count` tallest local maxima of the
// higher of the two joints' heights, at least 0.5 s apart, in time order.
std::vector<int> peak_frames(const Motion& m, bool hands, int count) {
  const int a = hands ? canonical::kLeftWrist : canonical::kLeftAnkle;
  const int b = hands ? canonical::kRightWrist : canonical::kRightAnkle;
  std::vector<double> h(static_cast<size_t>(m.frame_count()));
  WorldPose p;
  for (int f = 0; f < m.frame_count(); ++f) {
    compute_world_pose(m, f, &p);
    h[static_cast<size_t>(f)] =
        std::max(p.positions[static_cast<size_t>(a)].y(), p.positions[static_cast<size_t>(b)].y());
  }
  std::vector<int> order(h.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(),
            [&](int x, int y) { return h[static_cast<size_t>(x)] > h[static_cast<size_t>(y)]; });
  const int gap = static_cast<int>(0.5 * m.fps());
  std::vector<int> picked;
  for (int f : order) {
    if (static_cast<int>(picked.size()) >= count) break;
    bool far = true;
    for (int q : picked) far = far && std::abs(q - f) >= gap;
    if (far) picked.push_back(f);
  }
  std::sort(picked.begin(), picked.end());
  return picked;
}

// The frames to draw: --peaks, --at, else `count` spread over --start..--end. False (a message
// printed) for a bad --peaks or --at.
bool frames_to_draw(const Args& args, const Motion& first, int count, double start, double end,
                    std::vector<int>* frames) {
  if (args.has("peaks")) {
    const std::string what = args.get("peaks");
    if (what != "feet" && what != "hands") {
      std::fprintf(stderr, "meo: --peaks expects 'feet' or 'hands', got '%s'\n", what.c_str());
      return false;
    }
    *frames = peak_frames(first, what == "hands", count);
  } else if (args.has("at")) {
    std::stringstream ss(args.get("at"));
    std::string item;
    while (std::getline(ss, item, ',')) {
      char* e = nullptr;
      const long f = std::strtol(item.c_str(), &e, 10);
      if (item.empty() || *e != '\0' || f < 0 || f >= first.frame_count()) {
        std::fprintf(stderr, "meo: --at: '%s' is not a frame of %s (0-%d)\n", item.c_str(), args.positional[0].c_str(),
                     first.frame_count() - 1);
        return false;
      }
      frames->push_back(static_cast<int>(f));
    }
  } else {
    const int n = count;
    for (int i = 0; i < n; ++i) {
      const double t = n == 1 ? start : start + (end - start) * i / (n - 1);
      frames->push_back(std::clamp(static_cast<int>(std::lround(t * first.fps())), 0, first.frame_count() - 1));
    }
  }
  return true;
}

// Three edits or more: one block of rows each over the first motion.
int write_comparison(const Args& args, const std::vector<Retargeted>& motions, render::FilmstripOptions* o) {
  std::vector<const Motion*> overlays;
  std::vector<std::string> labels;
  for (size_t i = 1; i < motions.size(); ++i) {
    overlays.push_back(&motions[i].motion);
    labels.push_back(base_name(args.positional[i]));
  }
  o->title = args.get("title", base_name(args.positional[0]) + ": " + std::to_string(overlays.size()) + " edits");
  const Status s = render::write_comparison_png(motions[0].motion, overlays, labels, *o, args.get("output"));
  if (!s.ok()) {
    std::fprintf(stderr, "meo: %s\n", s.message().c_str());
    return 1;
  }
  std::printf("wrote %s (%zu frames x %zu motions)\n", args.get("output").c_str(), o->frames.size(), overlays.size());
  return 0;
}

// One motion in colour, or an edit in colour over the first motion in grey.
int write_strip(const Args& args, const std::vector<Retargeted>& motions, render::FilmstripOptions* o) {
  const Motion* reference = &motions[0].motion;
  const Motion* overlay = motions.size() > 1 ? &motions[1].motion : nullptr;
  if (overlay == nullptr) {
    // One motion: draw it in colour.
    overlay = reference;
    reference = nullptr;
    o->overlay_label = base_name(args.positional[0]);
  }
  const Status s = render::write_filmstrip_png(reference, overlay, *o, args.get("output"));
  if (!s.ok()) {
    std::fprintf(stderr, "meo: %s\n", s.message().c_str());
    return 1;
  }
  std::printf("wrote %s (%zu frames)\n", args.get("output").c_str(), o->frames.size());
  return 0;
}

}  // namespace

int cmd_render(int argc, char** argv) {
  Args args;
  if (!parse_args(argc, argv, {},
                  with_read_options({"frames", "start", "end", "at", "rig", "output", "title", "size", "peaks"}),
                  &args)) {
    return 2;
  }
  if (args.positional.empty() || args.positional.size() > 4 || !args.has("output")) {
    return usage_error("render");
  }
  MotionReadOptions ro;
  if (!read_options(args, &ro)) return 2;
  std::vector<Retargeted> motions;
  for (const std::string& path : args.positional) {
    Motion m;
    if (!load_motion(path, ro, &m)) return 1;
    Retargeted r;
    if (!retarget(m, args, &r)) return 1;
    motions.push_back(std::move(r));
  }
  const Motion& first = motions[0].motion;
  int count = 8, size = 220;
  double start = 0, end = first.duration();
  if (!int_option(args, "frames", 1, 64, &count) || !number_option(args, "start", &start) ||
      !number_option(args, "end", &end) || !int_option(args, "size", 80, 600, &size)) {
    return 2;
  }
  if (start < 0 || end < start || end > first.duration() + 1e-9) {
    std::fprintf(stderr, "meo: need 0 <= --start <= --end <= %.2f s (the clip's length)\n", first.duration());
    return 2;
  }
  render::FilmstripOptions o;
  o.panel_size = size;
  if (!frames_to_draw(args, first, count, start, end, &o.frames)) return 2;
  o.title = args.get("title", base_name(args.positional[0]) +
                                  (args.positional.size() > 1 ? " vs " + base_name(args.positional[1]) : ""));
  o.reference_label = base_name(args.positional[0]);
  if (motions.size() > 1) o.overlay_label = base_name(args.positional[1]);
  if (motions.size() > 2) return write_comparison(args, motions, &o);
  return write_strip(args, motions, &o);
}

}  // namespace meo::cli
