#include "meo/core/bvh/bvh_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_set>

#include "meo/core/bvh/bvh_layout.hpp"
#include "meo/core/bvh/bvh_numbers.hpp"
#include "meo/core/fk.hpp"
#include "meo/core/io/file_output.hpp"
#include "meo/core/limits.hpp"

namespace meo {
namespace {

constexpr double kCmuUnit = 0.056444;

struct Token {
  std::string_view text;
  int line = 0;
};

// Whitespace-separated tokens; '{' and '}' are tokens of their own even when glued to a word.
class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}

  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  int line() const { return line_; }
  size_t position() const { return pos_; }

  Token next() {
    skip_space();
    Token t;
    t.line = line_;
    if (pos_ >= text_.size()) return t;
    const size_t start = pos_;
    if (text_[pos_] == '{' || text_[pos_] == '}') {
      ++pos_;
    } else {
      while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '{' && text_[pos_] != '}') ++pos_;
    }
    t.text = text_.substr(start, pos_ - start);
    return t;
  }

  // The rest of the current line, trimmed (joint names may contain spaces).
  Token rest_of_line() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
    Token t;
    t.line = line_;
    const size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r' && text_[pos_] != '{') ++pos_;
    std::string_view s = text_.substr(start, pos_ - start);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    t.text = s;
    return t;
  }

  // Next non-empty physical line (for frame data).
  bool next_line(std::string_view* out, int* line_no) {
    while (pos_ < text_.size()) {
      const size_t start = pos_;
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      std::string_view l = text_.substr(start, pos_ - start);
      const int this_line = line_;
      if (pos_ < text_.size()) {
        ++pos_;
        ++line_;
      }
      if (l.find_first_not_of(" \t\r") != std::string_view::npos) {
        *out = l;
        *line_no = this_line;
        return true;
      }
    }
    return false;
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  std::string_view text_;
  size_t pos_ = 0;
  int line_ = 1;
};

bool parse_channel(std::string_view s, Channel* out) {
  static const struct {
    const char* name;
    Channel c;
  } kNames[] = {{"Xposition", Channel::kXpos}, {"Yposition", Channel::kYpos}, {"Zposition", Channel::kZpos},
                {"Xrotation", Channel::kXrot}, {"Yrotation", Channel::kYrot}, {"Zrotation", Channel::kZrot}};
  for (const auto& n : kNames) {
    if (s.size() == std::char_traits<char>::length(n.name) &&
        std::equal(s.begin(), s.end(), n.name, [](char a, char b) { return std::tolower(a) == std::tolower(b); })) {
      *out = n.c;
      return true;
    }
  }
  return false;
}

class Parser {
 public:
  Parser(std::string_view text, const BvhReadOptions& options, std::string name)
      : lex_(text), options_(options), name_(std::move(name)), text_size_(text.size()), limits_(limits()) {}

  Expected<Motion> run() {
    Token t = lex_.next();
    if (t.text != "HIERARCHY") return error(t.line, "expected HIERARCHY at the start of the file, found " + quote(t));
    t = lex_.next();
    if (t.text != "ROOT") return error(t.line, "expected ROOT, found " + quote(t));
    if (Status s = parse_hierarchy(t.line); !s.ok()) return s;
    t = lex_.next();
    if (t.text.empty()) return error(t.line, "the file ends after the hierarchy: missing MOTION section");
    if (t.text == "ROOT") return error(t.line, "more than one ROOT; only one skeleton per file is supported");
    if (t.text != "MOTION") return error(t.line, "expected MOTION after the hierarchy, found " + quote(t));
    return parse_motion();
  }

 private:
  Status error(int line, const std::string& what) const {
    return ParseError(name_ + ":" + std::to_string(line) + ": " + what);
  }
  static std::string quote(const Token& t) {
    if (t.text.empty()) return "the end of the file";
    return "'" + std::string(t.text.substr(0, 40)) + "'";
  }

  Status expect(std::string_view word) {
    Token t = lex_.next();
    if (t.text != word) return error(t.line, "expected '" + std::string(word) + "', found " + quote(t));
    return Status::Ok();
  }

  // A limit refusal at a line of the file: kParseError like every other problem of the file's content,
  // with the limit's name, value and how to raise it (docs/LIMITS.md).
  Status limit_error(int line, const std::string& limit, const std::string& what, double got) const {
    return ParseError(name_ + ":" + std::to_string(line) + ": " + limit_exceeded(limit, what, got).message());
  }

  // Numbers past the bvh_value limit are refused: they are no real pose, and their products overflow.
  Status check_magnitude(const Token& v, double d, const std::string& what) const {
    if (std::abs(d) <= limits_.bvh_value) return Status::Ok();
    return limit_error(v.line, "bvh_value", what + " " + quote(v) + " is absurd", std::abs(d));
  }

  Status parse_offset(Vec3* out) {
    Token t = lex_.next();
    if (t.text != "OFFSET") return error(t.line, "expected OFFSET, found " + quote(t));
    for (int k = 0; k < 3; ++k) {
      Token v = lex_.next();
      double d = 0;
      if (!parse_bvh_number(v.text, &d))
        return error(v.line, "OFFSET needs 3 numbers; " + quote(v) + " is not a number");
      if (!std::isfinite(d)) return error(v.line, "OFFSET value " + quote(v) + " is not finite");
      if (Status s = check_magnitude(v, d, "OFFSET value"); !s.ok()) return s;
      (*out)[k] = d;
    }
    return Status::Ok();
  }

  Status check_joint_room(int line) const {
    if (skeleton_.joint_count() < limits_.joints) return Status::Ok();
    return limit_error(line, "joints", "the hierarchy has too many joints (end sites included)",
                       static_cast<double>(skeleton_.joint_count()) + 1);
  }

  // One joint being read: its index, name and how many End Sites it has so far.
  struct OpenJoint {
    int index;
    std::string name;
    int end_sites;
  };

  // The hierarchy after ROOT, with an explicit stack of open joints (no recursion: a deep chain
  // cannot overflow the caller's stack; docs/LIMITS.md).
  Status parse_hierarchy(int root_line) {
    std::vector<OpenJoint> open;
    if (Status s = open_joint(-1, root_line, &open); !s.ok()) return s;
    while (!open.empty()) {
      Token t = lex_.next();
      if (t.text == "}") {
        open.pop_back();
      } else if (t.text == "JOINT") {
        if (Status s = open_joint(open.back().index, t.line, &open); !s.ok()) return s;
      } else if (t.text == "End") {
        OpenJoint& top = open.back();
        if (Status s = expect("Site"); !s.ok()) return s;
        if (Status s = expect("{"); !s.ok()) return s;
        Joint e;
        e.name = top.name + (top.end_sites == 0 ? "_End" : "_End" + std::to_string(top.end_sites + 1));
        ++top.end_sites;
        e.parent = top.index;
        e.end_site = true;
        if (Status s = parse_offset(&e.offset); !s.ok()) return s;
        if (Status s = expect("}"); !s.ok()) return s;
        if (Status s = check_joint_room(t.line); !s.ok()) return s;
        names_.insert(e.name);
        skeleton_.add_joint(std::move(e));
      } else {
        return error(t.line,
                     "expected JOINT, End Site or '}' inside joint '" + open.back().name + "', found " + quote(t));
      }
    }
    return Status::Ok();
  }

  // Reads a joint up to its channels, adds it and pushes it on `open`.
  Status open_joint(int parent, int line, std::vector<OpenJoint>* open) {
    Token name = lex_.rest_of_line();
    if (name.text.empty()) return error(line, "joint without a name");
    // What meo reads, meo writes (docs/LIMITS.md, "What meo writes, meo reads"): a name the writer
    // could not hold is refused here too.
    if (const char* problem = bvh_name_problem(name.text)) {
      return error(name.line, "joint name '" + bvh_safe_name(name.text.substr(0, 60)) + "' " + problem);
    }
    if (Status s = check_joint_room(line); !s.ok()) return s;
    if (Status s = expect("{"); !s.ok()) return s;
    Joint j;
    j.name = std::string(name.text);
    j.parent = parent;
    if (names_.count(j.name)) return error(name.line, "duplicate joint name '" + j.name + "'");
    if (Status s = parse_offset(&j.offset); !s.ok()) return s;
    Token t = lex_.next();
    if (t.text != "CHANNELS") return error(t.line, "expected CHANNELS for joint '" + j.name + "', found " + quote(t));
    Token count = lex_.next();
    double n = 0;
    if (!parse_bvh_number(count.text, &n) || n != std::floor(n) || n < 0 || n > 6) {
      return error(count.line, "CHANNELS count must be a whole number from 0 to 6, found " + quote(count));
    }
    if (channel_total_ + n > static_cast<double>(limits_.channels)) {
      return limit_error(count.line, "channels", "the hierarchy has too many channels", channel_total_ + n);
    }
    for (int k = 0; k < static_cast<int>(n); ++k) {
      Token c = lex_.next();
      Channel ch;
      if (!parse_channel(c.text, &ch)) {
        return error(c.line, "joint '" + j.name + "' declares " + std::to_string(static_cast<int>(n)) +
                                 " channels but " + quote(c) + " is not a channel name (Xposition ... Zrotation)");
      }
      if (std::find(j.channels.begin(), j.channels.end(), ch) != j.channels.end()) {
        return error(c.line, "joint '" + j.name + "' lists channel " + quote(c) + " twice");
      }
      j.channels.push_back(ch);
    }
    names_.insert(j.name);
    std::string joint_name = j.name;
    const int index = skeleton_.add_joint(std::move(j));
    channel_total_ += static_cast<int>(n);
    open->push_back({index, std::move(joint_name), 0});
    return Status::Ok();
  }

  // "Frames: N": a whole number within the limits, which the rest of the file can hold.
  Status parse_frame_count(int* frames) {
    Token t = lex_.next();
    if (t.text != "Frames:") {
      if (t.text == "Frames") {
        if (Status s = expect(":"); !s.ok()) return s;
      } else {
        return error(t.line, "expected 'Frames:' after MOTION, found " + quote(t));
      }
    }
    Token fc = lex_.next();
    double frames_d = 0;
    if (!parse_bvh_number(fc.text, &frames_d) || frames_d != std::floor(frames_d) || frames_d < 0) {
      return error(fc.line, "frame count must be a whole number, found " + quote(fc));
    }
    if (options_.max_frames > 0 && frames_d > options_.max_frames) {
      return error(fc.line, "frame count " + std::string(fc.text) + " is absurd (past BvhReadOptions::max_frames, " +
                                std::to_string(options_.max_frames) + ")");
    }
    // Every bound on the size of the motion is checked before it is allocated (docs/LIMITS.md): its
    // memory follows frames x joints, whatever the channels.
    if (options_.max_frames <= 0 && frames_d > static_cast<double>(limits_.frames)) {
      return limit_error(fc.line, "frames", "frame count " + std::string(fc.text) + " is absurd", frames_d);
    }
    if (frames_d * skeleton_.joint_count() > static_cast<double>(limits_.frame_joints)) {
      return limit_error(fc.line, "frame_joints",
                         "the motion would have too many frames x joints (" + std::string(fc.text) + " x " +
                             std::to_string(skeleton_.joint_count()) + ")",
                         frames_d * skeleton_.joint_count());
    }
    *frames = static_cast<int>(frames_d);
    // Every value takes at least two bytes ("0 ") and every frame line one; reject counts the file
    // cannot possibly hold.
    const size_t remaining = text_size_ - lex_.position();
    if (static_cast<double>(*frames) * std::max(1, channel_total_ * 2) > static_cast<double>(remaining) + 2) {
      return error(fc.line, "the header declares " + std::to_string(*frames) +
                                " frames but the file is too short to hold them (truncated?)");
    }
    return Status::Ok();
  }

  // "Frame Time: T": the frame rate it stands for (snapped to a whole rate), within the limits.
  Status parse_frame_time(double* out) {
    Token t = lex_.next();
    if (t.text != "Frame") return error(t.line, "expected 'Frame Time:', found " + quote(t));
    t = lex_.next();
    if (t.text != "Time:") return error(t.line, "expected 'Frame Time:', found 'Frame " + std::string(t.text) + "'");
    Token ft = lex_.next();
    double frame_time = 0;
    if (!parse_bvh_number(ft.text, &frame_time) || !std::isfinite(frame_time) || frame_time <= 0) {
      return error(ft.line, "Frame Time must be a positive number of seconds, found " + quote(ft));
    }
    double& fps = *out;
    fps = 1.0 / frame_time;
    // Headers store Frame Time rounded (0.0083333); snap to the whole rate it stands for.
    if (std::abs(fps - std::round(fps)) < 0.01) fps = std::round(fps);
    if (options_.fps_override > 0) fps = options_.fps_override;
    if (!(fps >= limits_.min_fps)) {
      return limit_error(ft.line, "min_fps", "Frame Time " + quote(ft) + " stands for a frame rate too low", fps);
    }
    if (!(fps <= limits_.max_fps)) {
      return limit_error(ft.line, "max_fps",
                         (options_.fps_override > 0 ? std::string("the frame-rate override")
                                                    : "Frame Time " + quote(ft) + " stands for a frame rate") +
                             " too high",
                         fps);
    }
    return Status::Ok();
  }

  Expected<Motion> parse_motion() {
    int frames = 0;
    if (Status s = parse_frame_count(&frames); !s.ok()) return s;
    double fps = 0;
    if (Status s = parse_frame_time(&fps); !s.ok()) return s;
    double scale = options_.unit_scale;
    if (scale <= 0) scale = detect_unit_scale(skeleton_);
    Skeleton sk = skeleton_;
    for (int j = 0; j < sk.joint_count(); ++j) sk.joint(j).offset *= scale;

    Motion motion(sk, fps, frames);
    motion.set_source_unit_scale(scale);
    motion.set_source_name(name_);
    std::vector<double> values(static_cast<size_t>(channel_total_));
    for (int f = 0; f < frames; ++f) {
      std::string_view line;
      int line_no = 0;
      if (!lex_.next_line(&line, &line_no)) {
        return error(lex_.line(), "the file ends after " + std::to_string(f) + " of the " + std::to_string(frames) +
                                      " frames the header declares (truncated file)");
      }
      if (Status s = parse_frame_line(line, line_no, f, &values); !s.ok()) return s;
      apply_frame(values, scale, f, &motion);
    }
    std::string_view extra;
    int extra_line = 0;
    if (lex_.next_line(&extra, &extra_line)) {
      return error(extra_line, "more frame lines than the " + std::to_string(frames) + " the header declares");
    }
    return motion;
  }

  Status parse_frame_line(std::string_view line, int line_no, int frame, std::vector<double>* values) const {
    size_t pos = 0;
    int k = 0;
    while (pos < line.size()) {
      while (pos < line.size() && (line[pos] == ' ' || line[pos] == '\t' || line[pos] == '\r')) ++pos;
      if (pos >= line.size()) break;
      size_t end = pos;
      while (end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != '\r') ++end;
      std::string_view tok = line.substr(pos, end - pos);
      if (k >= channel_total_) {
        return error(line_no, "frame " + std::to_string(frame) + " has more than the " +
                                  std::to_string(channel_total_) + " values the hierarchy's channels need");
      }
      double d = 0;
      if (!parse_bvh_number(tok, &d)) {
        return error(line_no, "frame " + std::to_string(frame) + ", value " + std::to_string(k + 1) + ": '" +
                                  std::string(tok.substr(0, 40)) + "' is not a number");
      }
      if (!std::isfinite(d)) {
        return error(line_no, "frame " + std::to_string(frame) + ", value " + std::to_string(k + 1) + ": '" +
                                  std::string(tok.substr(0, 40)) + "' is not finite");
      }
      if (std::abs(d) > limits_.bvh_value) {
        return limit_error(line_no, "bvh_value",
                           "frame " + std::to_string(frame) + ", value " + std::to_string(k + 1) + ": '" +
                               std::string(tok.substr(0, 40)) + "' is absurd",
                           std::abs(d));
      }
      (*values)[static_cast<size_t>(k++)] = d;
      pos = end;
    }
    if (k != channel_total_) {
      return error(line_no, "frame " + std::to_string(frame) + " has " + std::to_string(k) +
                                " values, but the hierarchy's channels need " + std::to_string(channel_total_));
    }
    return Status::Ok();
  }

  static void apply_frame(const std::vector<double>& values, double scale, int frame, Motion* motion) {
    const Skeleton& sk = motion->skeleton();
    size_t k = 0;
    for (int j = 0; j < sk.joint_count(); ++j) {
      const Joint& joint = sk.joint(j);
      if (joint.channels.empty()) continue;
      Vec3 t = joint.offset;
      Quat q = Quat::Identity();
      for (Channel c : joint.channels) {
        const double v = values[k++];
        switch (c) {
          case Channel::kXpos:
            t.x() = v * scale;
            break;
          case Channel::kYpos:
            t.y() = v * scale;
            break;
          case Channel::kZpos:
            t.z() = v * scale;
            break;
          case Channel::kXrot:
            q = q * Quat(Eigen::AngleAxisd(deg_to_rad(v), Vec3::UnitX()));
            break;
          case Channel::kYrot:
            q = q * Quat(Eigen::AngleAxisd(deg_to_rad(v), Vec3::UnitY()));
            break;
          case Channel::kZrot:
            q = q * Quat(Eigen::AngleAxisd(deg_to_rad(v), Vec3::UnitZ()));
            break;
        }
      }
      motion->rotation(frame, j) = q.normalized();
      if (joint.has_translation()) motion->set_translation(frame, j, t);
    }
  }

  Lexer lex_;
  BvhReadOptions options_;
  std::string name_;
  size_t text_size_;
  Limits limits_;
  Skeleton skeleton_;
  std::unordered_set<std::string> names_;
  int channel_total_ = 0;
};

// Longest leaf-to-leaf path through the tree, weighting each bone by its offset length.
double tree_diameter(const Skeleton& sk) {
  const int n = sk.joint_count();
  // first/second: the two longest paths from a joint down through different children. Children follow
  // their parents, so one backward pass finishes every joint before its parent reads it.
  std::vector<double> first(static_cast<size_t>(n), 0.0), second(static_cast<size_t>(n), 0.0);
  double best = 0;
  for (int c = n - 1; c >= 0; --c) {
    const size_t ci = static_cast<size_t>(c);
    best = std::max(best, first[ci] + second[ci]);
    const int p = sk.parent(c);
    if (p < 0) continue;
    const size_t pi = static_cast<size_t>(p);
    const double len = first[ci] + sk.joint(c).offset.norm();
    if (len > first[pi]) {
      second[pi] = first[pi];
      first[pi] = len;
    } else if (len > second[pi]) {
      second[pi] = len;
    }
  }
  return best;
}

}  // namespace

double detect_unit_scale(const Skeleton& skeleton_in_file_units) {
  const double d = tree_diameter(skeleton_in_file_units);
  if (d <= 0) return 1.0;
  static const double kCandidates[] = {1.0, 0.01, 0.001, 0.0254, kCmuUnit};
  double best = 1.0, best_err = 1e300;
  for (double s : kCandidates) {
    const double err = std::abs(std::log(d * s / 1.9));
    if (err < best_err) {
      best_err = err;
      best = s;
    }
  }
  return best;
}

double parse_unit_scale(const std::string& text) {
  if (text == "m" || text == "metres" || text == "meters") return 1.0;
  if (text == "cm") return 0.01;
  if (text == "mm") return 0.001;
  if (text == "inch" || text == "in") return 0.0254;
  if (text == "cmu") return kCmuUnit;
  double v = 0;
  if (parse_bvh_number(text, &v) && std::isfinite(v) && v > 0) return v;
  return 0.0;
}

Expected<Motion> read_bvh_string(std::string_view text, const BvhReadOptions& options, const std::string& name) {
  if (options.fps_override < 0 || !std::isfinite(options.fps_override)) {
    return InvalidArgument(name + ": frame-rate override must be positive");
  }
  if (options.unit_scale < 0 || !std::isfinite(options.unit_scale)) {
    return InvalidArgument(name + ": unit scale must be positive");
  }
  if (Status s = check_unit_scale(options.unit_scale, name + ": unit scale"); !s.ok()) return s;
  return Parser(text, options, name).run();
}

Expected<Motion> read_bvh_file(const std::string& path, const BvhReadOptions& options) {
  // A regular file only (a directory, FIFO or device is refused by name), at most 1 GiB
  // (docs/LIMITS.md, "Files").
  constexpr std::uint64_t kMaxBvhFileBytes = std::uint64_t{1} << 30;
  auto text = read_regular_file(path, kMaxBvhFileBytes, "BVH file");
  if (!text) return text.status();
  if (text->empty()) return ParseError(path + ":1: the file is empty");
  return read_bvh_string(*text, options, path);
}

}  // namespace meo
