// Filmstrip picture of canonical motions: evenly spaced (or chosen) frames in columns, a side
// view and a front view in rows, a reference motion in grey under a second one in colour.
#pragma once

#include <string>
#include <vector>

#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo::render {

struct FilmstripOptions {
  std::vector<int> frames;  // frames of the first motion to show
  std::string title;
  std::string reference_label;  // legend text for the grey motion
  std::string overlay_label;    // legend text for the coloured one
  int panel_size = 220;         // pixels per panel (square)
};

// `reference` (grey; may be null) and `overlay` (colour; may be null) are canonical motions.
// Frame f of the reference is matched with the overlay frame at the same time in seconds.
// Errors: kIoError when the PNG cannot be written.
Status write_filmstrip_png(const Motion* reference, const Motion* overlay, const FilmstripOptions& options,
                           const std::string& path);

// The same frames of several motions over one reference: a side and a front row per motion, each
// block labelled, so the motions can be compared column by column (e.g. spline vs diffusion).
Status write_comparison_png(const Motion& reference, const std::vector<const Motion*>& overlays,
                            const std::vector<std::string>& labels, const FilmstripOptions& options,
                            const std::string& path);

// One row per motion (side view), each sampled at `columns` evenly spaced moments of its own length,
// drawn in colour over motion 0 (grey) at the same moment of its length: a whole session at a glance.
Status write_session_strip_png(const std::vector<const Motion*>& motions, const std::vector<std::string>& labels,
                               const std::string& title, int columns, int panel_size, const std::string& path);

}  // namespace meo::render
