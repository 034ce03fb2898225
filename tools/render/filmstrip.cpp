#include "filmstrip.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "meo/core/fk.hpp"
#include "meo/core/io/file_output.hpp"
#include "meo/core/rig/canonical_body.hpp"

namespace meo::render {
namespace {

using namespace canonical;

struct Rgb {
  double r, g, b;
};

enum class Side { kLeft, kRight, kCentre };

Side side_of(int joint) {
  const std::string n = kNames[static_cast<size_t>(joint)];
  if (n.rfind("left_", 0) == 0) return Side::kLeft;
  if (n.rfind("right_", 0) == 0) return Side::kRight;
  return Side::kCentre;
}

// Character axes around frame f: the hip line averaged over +-0.5 s gives left; forward is
// left x up. Averaging keeps the view steady while the hips twist during a kick.
void facing(const Motion& m, int f, Vec3* forward, Vec3* left) {
  WorldPose p;
  Vec3 l = Vec3::Zero();
  const int half = static_cast<int>(0.5 * m.fps());
  const int step = std::max(1, half / 10);
  // In 64 bits: f +- half and k + step must not overflow int at absurd frame rates (docs/LIMITS.md).
  for (long long k = std::max<long long>(0, static_cast<long long>(f) - half);
       k <= std::min<long long>(m.frame_count() - 1, static_cast<long long>(f) + half); k += step) {
    compute_world_pose(m, static_cast<int>(k), &p);
    l += p.positions[kLeftHip] - p.positions[kRightHip];
  }
  l.y() = 0;
  if (l.norm() < 1e-9) l = Vec3::UnitX();
  *left = l.normalized();
  *forward = left->cross(Vec3::UnitY()).normalized();
}

int frame_at_time(const Motion& m, double t) {
  return std::clamp(static_cast<int>(std::lround(t * m.fps())), 0, m.frame_count() - 1);
}

void draw_pose(cairo_t* cr, const WorldPose& pose, const Vec3& axis, const Vec3& centre, double scale, double ox,
               double floor_y, bool grey) {
  auto project = [&](const Vec3& p, double* x, double* y) {
    *x = ox + (p - centre).dot(axis) * scale;
    *y = floor_y - p.y() * scale;
  };
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  // Far side first so the near limbs sit on top.
  for (int pass = 0; pass < 2; ++pass) {
    for (int j = 1; j < kJointCount; ++j) {
      const Side s = side_of(j);
      const bool first_pass = s == Side::kRight;
      if ((pass == 0) != first_pass) continue;
      Rgb c;
      if (grey) {
        c = {0.62, 0.62, 0.62};
      } else if (s == Side::kLeft) {
        c = {0.13, 0.42, 0.85};
      } else if (s == Side::kRight) {
        c = {0.90, 0.35, 0.10};
      } else {
        c = {0.15, 0.15, 0.15};
      }
      double x0, y0, x1, y1;
      project(pose.positions[static_cast<size_t>(kParents[static_cast<size_t>(j)])], &x0, &y0);
      project(pose.positions[static_cast<size_t>(j)], &x1, &y1);
      cairo_set_source_rgba(cr, c.r, c.g, c.b, grey ? 0.8 : 1.0);
      cairo_set_line_width(cr, grey ? 5.0 : 3.0);
      cairo_move_to(cr, x0, y0);
      cairo_line_to(cr, x1, y1);
      cairo_stroke(cr);
    }
  }
  double hx, hy;
  project(pose.positions[kHead], &hx, &hy);
  cairo_set_source_rgba(cr, grey ? 0.62 : 0.15, grey ? 0.62 : 0.15, grey ? 0.62 : 0.15, grey ? 0.8 : 1.0);
  cairo_arc(cr, hx, hy - 0.06 * scale, 0.07 * scale, 0, 2 * kPi);
  cairo_set_line_width(cr, grey ? 4.0 : 2.5);
  cairo_stroke(cr);
}

double max_height(const Motion& m) {
  double h = 0;
  WorldPose p;
  const int step = std::max(1, m.frame_count() / 200);
  for (int f = 0; f < m.frame_count(); f += step) {
    compute_world_pose(m, f, &p);
    for (const Vec3& v : p.positions) h = std::max(h, v.y());
  }
  return h;
}

void text(cairo_t* cr, double x, double y, double size, const std::string& s, bool bold = false) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

cairo_status_t append_png(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// The PNG is encoded in memory, then written like every other output: a mkstemp temporary renamed
// into place, never over a symlink or a non-regular file (include/meo/core/io/file_output.hpp).
Status finish_png(cairo_surface_t* surface, cairo_t* cr, const std::string& path) {
  cairo_destroy(cr);
  std::string png;
  const cairo_status_t st = cairo_surface_write_to_png_stream(surface, append_png, &png);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS) {
    return IoError(path + ": cannot encode PNG (" + std::string(cairo_status_to_string(st)) + ")");
  }
  return write_file_atomic(path, png);
}

// A panel's background and floor line; returns the floor's y.
double draw_panel(cairo_t* cr, double x0, double y0, int panel, double shade_r, double shade_g, double shade_b) {
  cairo_set_source_rgb(cr, shade_r, shade_g, shade_b);
  cairo_rectangle(cr, x0 + 2, y0 + 2, panel - 4, panel - 4);
  cairo_fill(cr);
  const double floor_y = y0 + panel - 12;
  cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
  cairo_set_line_width(cr, 1.0);
  cairo_move_to(cr, x0 + 6, floor_y);
  cairo_line_to(cr, x0 + panel - 6, floor_y);
  cairo_stroke(cr);
  return floor_y;
}

}  // namespace

namespace {

// A side row and a front row of panels at y0: `reference` in grey (may be null) under `overlay`.
void draw_rows(cairo_t* cr, const Motion* reference, const Motion* overlay, const FilmstripOptions& options,
               double scale, int label_w, double y0, const char* side_label, const char* front_label,
               bool frame_headers, double header_y) {
  const Motion* first = reference != nullptr ? reference : overlay;
  const int panel = options.panel_size;
  const char* rows[] = {side_label, front_label};
  for (int r = 0; r < 2; ++r) {
    const double y = y0 + r * panel;
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    text(cr, 10, y + panel / 2.0, 14, rows[r], true);
    for (size_t c = 0; c < options.frames.size(); ++c) {
      const double x0 = label_w + static_cast<double>(c) * panel;
      const int f = std::clamp(options.frames[c], 0, first->frame_count() - 1);
      Vec3 forward, left;
      facing(*first, f, &forward, &left);
      const Vec3 axis = r == 0 ? forward : left;
      const double t = f / first->fps();
      const double floor_y =
          draw_panel(cr, x0, y, panel, r == 0 ? 0.97 : 0.95, r == 0 ? 0.97 : 0.96, r == 0 ? 0.98 : 0.97);
      WorldPose p;
      compute_world_pose(*first, f, &p);
      const Vec3 centre = p.positions[kPelvis];
      const double ox = x0 + panel / 2.0;
      if (reference != nullptr) draw_pose(cr, p, axis, centre, scale, ox, floor_y, overlay != nullptr);
      if (overlay != nullptr) {
        WorldPose q;
        compute_world_pose(*overlay, frame_at_time(*overlay, t), &q);
        draw_pose(cr, q, axis, centre, scale, ox, floor_y, false);
      }
      if (r == 0 && frame_headers) {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "frame %d  %.2f s", f, t);
        cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
        text(cr, x0 + 8, header_y, 13, buf);
      }
    }
  }
}

}  // namespace

Status write_filmstrip_png(const Motion* reference, const Motion* overlay, const FilmstripOptions& options,
                           const std::string& path) {
  const Motion* first = reference != nullptr ? reference : overlay;
  if (first == nullptr || options.frames.empty()) return InvalidArgument("render: nothing to draw");
  const int cols = static_cast<int>(options.frames.size());
  const int panel = options.panel_size;
  const int label_w = 70, header_h = 70, col_header = 26;
  const int width = label_w + cols * panel + 10;
  const int height = header_h + col_header + 2 * panel + 10;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  double top = max_height(*first);
  if (overlay != nullptr && overlay != first) top = std::max(top, max_height(*overlay));
  const double scale = (panel - 24) / std::max(top + 0.15, 0.5);

  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, 10, 26, 17, options.title, true);
  double lx = 10;
  if (reference != nullptr && overlay != nullptr) {
    cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
    text(cr, lx, 52, 13, "grey: " + options.reference_label);
    lx += 20 + 7.5 * static_cast<double>(options.reference_label.size() + 6);
  }
  if (overlay != nullptr) {
    cairo_set_source_rgb(cr, 0.13, 0.42, 0.85);
    text(cr, lx, 52, 13, "colour: " + options.overlay_label + "  (blue = left, orange = right)");
  }
  draw_rows(cr, reference, overlay, options, scale, label_w, header_h + col_header, "side", "front", true,
            header_h + 18);
  return finish_png(surface, cr, path);
}

Status write_comparison_png(const Motion& reference, const std::vector<const Motion*>& overlays,
                            const std::vector<std::string>& labels, const FilmstripOptions& options,
                            const std::string& path) {
  if (overlays.empty() || overlays.size() != labels.size() || options.frames.empty()) {
    return InvalidArgument("render: a comparison needs motions, one label each, and frames");
  }
  const int cols = static_cast<int>(options.frames.size());
  const int panel = options.panel_size;
  const int label_w = 110, header_h = 70, col_header = 26, gap = 30;
  const int blocks = static_cast<int>(overlays.size());
  const int width = label_w + cols * panel + 10;
  const int height = header_h + col_header + blocks * (2 * panel + gap) + 10;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double top = max_height(reference);
  for (const Motion* m : overlays) top = std::max(top, max_height(*m));
  const double scale = (panel - 24) / std::max(top + 0.15, 0.5);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, 10, 26, 17, options.title, true);
  cairo_set_source_rgb(cr, 0.55, 0.55, 0.55);
  text(cr, 10, 52, 13,
       "grey: " + options.reference_label + "    colour: each row's motion (blue = left, orange = right)");
  for (int b = 0; b < blocks; ++b) {
    const double y0 = header_h + col_header + b * (2 * panel + gap);
    draw_rows(cr, &reference, overlays[static_cast<size_t>(b)], options, scale, label_w, y0,
              labels[static_cast<size_t>(b)].c_str(), "front", b == 0, header_h + 18);
  }
  return finish_png(surface, cr, path);
}

Status write_session_strip_png(const std::vector<const Motion*>& motions, const std::vector<std::string>& labels,
                               const std::string& title, int columns, int panel, const std::string& path) {
  if (motions.empty() || columns < 1) return InvalidArgument("render: nothing to draw");
  const int label_w = 250, header_h = 44;
  const int rows = static_cast<int>(motions.size());
  const int width = label_w + columns * panel + 10;
  const int height = header_h + rows * panel + 10;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double top = 0;
  for (const Motion* m : motions) top = std::max(top, max_height(*m));
  const double scale = (panel - 24) / std::max(top + 0.15, 0.5);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  text(cr, 10, 26, 17, title, true);
  const Motion& ref = *motions[0];
  for (int r = 0; r < rows; ++r) {
    const Motion& m = *motions[static_cast<size_t>(r)];
    const double y0 = header_h + r * panel;
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    // Labels wrap at about 30 characters.
    const std::string& label = labels[static_cast<size_t>(r)];
    std::vector<std::string> lines;
    std::string line;
    for (size_t i = 0, start = 0; i <= label.size(); ++i) {
      if (i == label.size() || label[i] == ' ') {
        const std::string word = label.substr(start, i - start);
        if (!line.empty() && line.size() + word.size() > 30) {
          lines.push_back(line);
          line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
        start = i + 1;
      }
    }
    if (!line.empty()) lines.push_back(line);
    for (size_t i = 0; i < lines.size(); ++i)
      text(cr, 10, y0 + 24 + 17.0 * static_cast<double>(i), 13, lines[i], i == 0);
    for (int c = 0; c < columns; ++c) {
      const double phase = columns == 1 ? 0.0 : static_cast<double>(c) / (columns - 1);
      const int f = static_cast<int>(std::lround(phase * (m.frame_count() - 1)));
      const int g = static_cast<int>(std::lround(phase * (ref.frame_count() - 1)));
      const double x0 = label_w + c * panel;
      const double floor_y = draw_panel(cr, x0, y0, panel, 0.97, 0.97, 0.98);
      Vec3 forward, left;
      facing(ref, g, &forward, &left);
      WorldPose p, q;
      compute_world_pose(ref, g, &p);
      compute_world_pose(m, f, &q);
      const Vec3 centre = p.positions[kPelvis];
      const double ox = x0 + panel / 2.0;
      if (r > 0) draw_pose(cr, p, forward, centre, scale, ox, floor_y, true);
      draw_pose(cr, q, forward, centre, scale, ox, floor_y, false);
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%.2f s", f / m.fps());
      cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
      text(cr, x0 + 8, y0 + 18, 12, buf);
    }
  }
  return finish_png(surface, cr, path);
}

}  // namespace meo::render
