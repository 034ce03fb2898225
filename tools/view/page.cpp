#include "view/page.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "meo/core/fk.hpp"
#include "meo/core/query/motion_query.hpp"
#include "meo/core/rig/canonical_body.hpp"
#include "view/assets.hpp"

namespace meo::cli::view {

using nlohmann::json;

std::string base64(const void* bytes, size_t size) {
  static const char* const kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(bytes);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < size; i += 3) {
    const unsigned v = (p[i] << 16) | (p[i + 1] << 8) | p[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < size) {
    const unsigned v = (p[i] << 16) | (i + 1 < size ? p[i + 1] << 8 : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < size ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {

std::string float32_base64(const std::vector<float>& values) {
  static_assert(sizeof(float) == 4, "Float32");
  // The page reads the bytes as a Float32Array: little-endian, as on every host meo builds for.
  return base64(values.data(), values.size() * sizeof(float));
}

json runs_json(const std::vector<ContactRun>& runs) {
  json out = json::array();
  for (const ContactRun& r : runs) out.push_back({r.first, r.last});
  return out;
}

}  // namespace

json motion_json(const ViewMotion& m) {
  const Motion& motion = *m.motion;
  const int frames = motion.frame_count();
  const int joints = canonical::kJointCount;
  // Compact: the root as Float32 per frame, every joint relative to it as Int16 millimetres
  // (a body is far smaller than the +-32.7 m this holds; further offsets are clamped).
  std::vector<float> root(static_cast<size_t>(frames) * 3);
  std::vector<int16_t> rel(static_cast<size_t>(frames) * joints * 3);
  // FK in blocks keeps the temporary small for long clips.
  const int block = 4096;
  for (int first = 0; first < frames; first += block) {
    const int count = std::min(block, frames - first);
    const std::vector<Vec3> p = compute_world_positions(motion, first, count);
    for (int f = 0; f < count; ++f) {
      const Vec3& r = p[static_cast<size_t>(f) * joints];
      float* ro = &root[static_cast<size_t>(first + f) * 3];
      for (int k = 0; k < 3; ++k) ro[k] = static_cast<float>(r[k]);
      for (int j = 0; j < joints; ++j) {
        const Vec3 d = p[static_cast<size_t>(f) * joints + j] - r;
        int16_t* out = &rel[(static_cast<size_t>(first + f) * joints + j) * 3];
        for (int k = 0; k < 3; ++k)
          out[k] = static_cast<int16_t>(std::lround(std::clamp(d[k] * 1000.0, -32767.0, 32767.0)));
      }
    }
  }
  // Channel by channel (66 of them), the change from the previous frame (mod 2^16), deflated: smooth
  // motion makes small numbers, which zlib packs several times smaller than the raw Int16.
  std::vector<uint16_t> delta(rel.size());
  const size_t channels = static_cast<size_t>(joints) * 3;
  for (size_t c = 0; c < channels; ++c) {
    uint16_t prev = 0;
    for (size_t f = 0; f < static_cast<size_t>(frames); ++f) {
      const auto v = static_cast<uint16_t>(rel[f * channels + c]);
      delta[c * static_cast<size_t>(frames) + f] = static_cast<uint16_t>(v - prev);
      prev = v;
    }
  }
  std::vector<unsigned char> packed(compressBound(static_cast<uLong>(delta.size() * 2)));
  uLongf packed_size = static_cast<uLongf>(packed.size());
  if (compress2(packed.data(), &packed_size, reinterpret_cast<const Bytef*>(delta.data()),
                static_cast<uLong>(delta.size() * 2), 6) != Z_OK) {
    packed_size = 0;  // cannot happen with a compressBound buffer; the page then reports bad data
  }
  packed.resize(packed_size);
  const MotionAnalysis analysis(motion);
  json j = {{"name", m.name},
            {"label", m.label},
            {"fps", motion.fps()},
            {"frames", frames},
            {"root", float32_base64(root)},
            {"joints_mm_deflate", base64(packed.data(), packed.size())},
            {"contacts",
             {{"left", runs_json(analysis.contact_runs(canonical::kLeftAnkle))},
              {"right", runs_json(analysis.contact_runs(canonical::kRightAnkle))}}},
            {"loaded_from", m.loaded_from}};
  if (m.source_times.empty()) {
    j["source_times"] = nullptr;
  } else {
    std::vector<float> t(m.source_times.begin(), m.source_times.end());
    j["source_times"] = float32_base64(t);
  }
  j["report"] = m.report_json.empty() ? json(nullptr) : json::parse(m.report_json, nullptr, false);
  if (j["report"].is_discarded()) j["report"] = nullptr;
  return j;
}

json skeleton_json() {
  json parents = json::array(), names = json::array();
  for (int i = 0; i < canonical::kJointCount; ++i) {
    parents.push_back(canonical::kParents[static_cast<size_t>(i)]);
    names.push_back(canonical::kNames[static_cast<size_t>(i)]);
  }
  return {{"parents", parents}, {"joints", names}};
}

namespace {

void replace_once(std::string* text, const std::string& key, const std::string& value) {
  const size_t at = text->find(key);
  if (at != std::string::npos) text->replace(at, key.size(), value);
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

Expected<std::string> make_page(const std::string& title, const std::string& mode, const json& data) {
  if (!kHaveThree) {
    return Unsupported(
        "this meo was built without three.js: node_modules/three was not found when meo was configured "
        "(run `npm ci` in the source tree, then reconfigure and rebuild meo)");
  }
  // Inside <script type="application/json">, "</" must not appear: nlohmann leaves '/' alone.
  std::string payload = data.dump(-1, ' ', false, json::error_handler_t::replace);
  for (size_t at = payload.find("</"); at != std::string::npos; at = payload.find("</", at + 3)) {
    payload.replace(at, 2, "<\\/");
  }
  std::string script;
  size_t total = 0;
  for (int i = 0; i < kScriptChunkCount; ++i) total += std::strlen(kScriptChunks[i]);
  script.reserve(total);
  for (int i = 0; i < kScriptChunkCount; ++i) script += kScriptChunks[i];
  std::string page = kPage;
  replace_once(&page, "{{TITLE}}", html_escape(title));
  replace_once(&page, "{{MODE}}", mode);
  replace_once(&page, "{{STYLE}}", kStyle);
  // Data and script last: they are large, and their text is never searched for keys.
  const size_t data_at = page.find("{{DATA}}");
  const size_t script_at = page.find("{{SCRIPT}}");
  if (data_at == std::string::npos || script_at == std::string::npos || script_at < data_at) {
    return InvalidArgument("page.html lacks {{DATA}} before {{SCRIPT}}");
  }
  std::string out;
  out.reserve(page.size() + payload.size() + script.size());
  out.append(page, 0, data_at);
  out += payload;
  out.append(page, data_at + 8, script_at - data_at - 8);
  out += script;
  out.append(page, script_at + 10, std::string::npos);
  return out;
}

std::vector<double> time_map_from_report(const json& report, int frames_out, double fps) {
  std::vector<double> out(static_cast<size_t>(std::max(frames_out, 0)));
  for (int f = 0; f < frames_out; ++f) out[static_cast<size_t>(f)] = f / fps;
  if (!report.is_object() || !report.contains("ops") || !report["ops"].is_array() || fps <= 0) return out;
  // Knots (output seconds, loaded seconds), from each speed op's stretch and new length.
  struct Seg {
    double a, b, out_len;
  };
  std::vector<Seg> segs;
  for (const json& op : report["ops"]) {
    if (!op.is_object() || op.value("op", "") != "do_change_speed") continue;
    const double a = op.value("first_frame", -1) / fps, b = op.value("last_frame", -1) / fps;
    const double len = op.value("output_seconds", -1.0);
    if (a < 0 || b < a || len < 0) return out;
    segs.push_back({a, b, len});
  }
  if (segs.empty()) return out;
  std::sort(segs.begin(), segs.end(), [](const Seg& x, const Seg& y) { return x.a < y.a; });
  std::vector<std::pair<double, double>> knots = {{0.0, 0.0}};
  double shift = 0, last_b = 0;
  for (const Seg& s : segs) {
    if (s.a < last_b) return out;  // overlapping stretches: not a map this can rebuild
    knots.push_back({s.a + shift, s.a});
    knots.push_back({s.a + shift + s.out_len, s.b});
    shift += s.out_len - (s.b - s.a);
    last_b = s.b;
  }
  const double in_len = report.value("seconds_in", 0.0);
  knots.push_back({in_len + shift, in_len});
  // The rebuilt length must match the motion it describes (within a frame).
  if (std::abs(knots.back().first - (frames_out - 1) / fps) > 1.5 / fps) return out;
  size_t k = 0;
  for (int f = 0; f < frames_out; ++f) {
    const double t = f / fps;
    while (k + 2 < knots.size() && knots[k + 1].first < t) ++k;
    const auto& p = knots[k];
    const auto& q = knots[k + 1];
    const double u = q.first > p.first ? std::clamp((t - p.first) / (q.first - p.first), 0.0, 1.0) : 1.0;
    out[static_cast<size_t>(f)] = p.second + u * (q.second - p.second);
  }
  return out;
}

}  // namespace meo::cli::view
