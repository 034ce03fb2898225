// Writing the viewer page and the motion data it draws (docs/WEB_EDITOR.md). Positions come from
// meo's FK on the canonical body, packed compactly in base64 (the root as Float32, the joints as Int16
// millimetres from it, delta-coded per channel and deflated); the page decodes them once and updates instanced meshes
// per frame.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "meo/core/engine/edit_report.hpp"
#include "meo/core/motion.hpp"
#include "meo/core/status.hpp"

namespace meo::cli::view {

// One motion as the page draws it.
struct ViewMotion {
  std::string name;                  // "motion_1", or the file name
  std::string label;                 // what made it ("kick higher"), shown in the legend
  const Motion* motion = nullptr;    // canonical (22 joints)
  std::vector<double> source_times;  // per frame, seconds of the source it shows (empty: identity)
  int loaded_from = -1;              // index into the page's motion list of the motion the edit loaded (-1: none)
  std::string report_json;           // the edit report (empty: none)
};

// {"name", "label", "fps", "frames", "root" (base64 Float32, frames x 3, metres), "joints_mm_deflate"
// (base64 zlib of little-endian Uint16: for each of the 66 channels (joint x xyz) in turn, per frame
// the change mod 2^16 of that joint's Int16 millimetres from the root), "source_times"
// (base64 Float32 or null), "contacts": {"left": [[a,b],...], "right": [...]}, "loaded_from",
// "report" (object or null)}.
nlohmann::json motion_json(const ViewMotion& m);

// The skeleton all motions share: {"parents": [...], "joints": [...]}.
nlohmann::json skeleton_json();

// The page: `data` goes into <script id="meo-data" type="application/json">; mode "view" or "serve".
// Fails when three.js was not bundled at build time.
Expected<std::string> make_page(const std::string& title, const std::string& mode, const nlohmann::json& data);

std::string base64(const void* bytes, size_t size);

// Rebuilds the time map of an edit from its report's speed operations (each names the stretch of
// the loaded motion it retimed and its new length): per output frame, seconds of the loaded motion.
// Without speed operations, or when the lengths disagree with frames_out, the identity.
std::vector<double> time_map_from_report(const nlohmann::json& report, int frames_out, double fps);

}  // namespace meo::cli::view
