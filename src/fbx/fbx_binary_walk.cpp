// The binary FBX node record tree, walked with an explicit stack (meo/fbx/fbx_prescan.hpp;
// docs/LIMITS.md, "FBX files"). Layout: a 27-byte header whose last word is the version; then records of
// end offset, property count, property bytes (32-bit words before version 7500, 64-bit from it), a
// one-byte name length, the name, the properties, and nested records closed by a zero sentinel.
// The walk follows the same offsets and the same structural checks as Assimp's binary tokenizer, so
// where it stops, Assimp stops too (with its own error).
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "fbx_records.hpp"

namespace meo::fbx {
namespace {

constexpr size_t kHeaderBytes = 27;
constexpr size_t kVersionAt = 23;
constexpr double kZlibMaxRatio = 1032;                   // deflate cannot expand a byte into more than 1032
constexpr uint64_t kMaxCurveValues = uint64_t{1} << 23;  // the values of one curve the pre-scan reads

class Cursor {
 public:
  Cursor(std::string_view b, size_t pos) : b_(b), pos_(pos) {}
  size_t pos() const { return pos_; }
  void seek(size_t p) { pos_ = p; }
  // Reads a little-endian unsigned of `n` bytes below `end`; false past it.
  bool word(size_t n, size_t end, uint64_t* out) {
    if (end > b_.size() || pos_ > end || end - pos_ < n) return false;
    uint64_t v = 0;
    for (size_t i = 0; i < n; ++i) v |= uint64_t{static_cast<unsigned char>(b_[pos_ + i])} << (8 * i);
    pos_ += n;
    *out = v;
    return true;
  }
  bool skip(uint64_t n, size_t end) {
    if (end > b_.size() || pos_ > end || end - pos_ < n) return false;
    pos_ += static_cast<size_t>(n);
    return true;
  }
  std::string_view text(size_t at, size_t n) const { return b_.substr(at, n); }

 private:
  std::string_view b_;
  size_t pos_;
};

// The keys Assimp adds between the values of a curve (`raw`: `count` little-endian floats or doubles,
// as `type` says): one per further 180 of each step; false for a value that is not finite.
bool curve_value_steps(std::string_view raw, char type, uint64_t count, double* steps) {
  const size_t stride = type == 'd' ? 8 : 4;
  double last = 0;
  for (uint64_t i = 0; i < count; ++i) {
    double v = 0;
    if (type == 'd') {
      std::memcpy(&v, raw.data() + i * stride, 8);
    } else {
      float f = 0;
      std::memcpy(&f, raw.data() + i * stride, 4);
      v = f;
    }
    if (!std::isfinite(v)) return false;
    if (i > 0) *steps += assimp_added_keys(last, v);
    last = v;
  }
  return true;
}

// One property at the cursor, below `end`: its value as text (the first three only, for ids and
// connection types), and an array's lengths checked. Returns false where Assimp's tokenizer fails.
struct PropertyReader {
  const std::string& path;
  FbxCensus* census;
  Status refusal = Status::Ok();

  bool read(Cursor& c, size_t end, FbxRecord* rec, bool first) {
    uint64_t type = 0;
    if (!c.word(1, end, &type)) return false;
    uint64_t v = 0;
    switch (static_cast<char>(type)) {
      case 'Y':
        return c.skip(2, end);
      case 'C':
        return c.skip(1, end);
      case 'I':
        if (!c.word(4, end, &v)) return false;
        if (rec->values.size() < 3) rec->values.push_back(std::to_string(static_cast<int32_t>(v)));
        return true;
      case 'F':
        return c.skip(4, end);
      case 'D':
        return c.skip(8, end);
      case 'L':
        if (!c.word(8, end, &v)) return false;
        if (rec->values.size() < 3) rec->values.push_back(std::to_string(v));
        return true;
      case 'R':
        return c.word(4, end, &v) && c.skip(v, end);
      case 'S': {
        if (!c.word(4, end, &v)) return false;
        const size_t at = c.pos();
        if (!c.skip(v, end)) return false;
        if (rec->values.size() < 3) rec->values.push_back(std::string(c.text(at, static_cast<size_t>(v))));
        return true;
      }
      case 'b':
        c.seek(end);
        return true;
      case 'f':
      case 'd':
      case 'l':
      case 'i':
      case 'c':
        return array(c, end, static_cast<char>(type), rec, first);
      default:
        return false;
    }
  }

  bool array(Cursor& c, size_t end, char type, FbxRecord* rec, bool first) {
    const size_t at = c.pos() - 1;
    uint64_t count = 0, encoding = 0, stored = 0;
    if (!c.word(4, end, &count) || !c.word(4, end, &encoding) || !c.word(4, end, &stored)) return false;
    const uint64_t stride = (type == 'd' || type == 'l') ? 8 : (type == 'c' ? 1 : 4);
    const uint64_t decoded = count * stride;  // at most 2^32 * 8: no overflow
    auto refuse = [&](const std::string& why) {
      refusal = ParseError(path + ": the FBX array at byte " + std::to_string(at) + " declares " +
                           std::to_string(count) + " values (" + std::to_string(decoded) + " bytes) " + why);
      return false;
    };
    // Assimp compares the lengths in 32 bits, then reads `count` values from a buffer of the
    // wrapped size; a zlib array it sizes from `count` alone.
    if (encoding == 0 && decoded != stored) return refuse("but stores " + std::to_string(stored) + " bytes");
    if (encoding == 1 && (decoded >= (uint64_t{1} << 32) ||
                          static_cast<double>(decoded) > kZlibMaxRatio * static_cast<double>(stored) + 1024)) {
      return refuse("from " + std::to_string(stored) + " compressed bytes, more than zlib can hold");
    }
    census->array_bytes += static_cast<double>(decoded);
    if (census->array_bytes > kMaxFbxArrayBytes) {
      return refuse("and brings the file's decoded arrays past the fixed bound of 2 GiB (docs/LIMITS.md)");
    }
    if (first) rec->first_array = static_cast<int64_t>(count);
    const size_t data = c.pos();
    if (!c.skip(stored, end)) return false;
    if (first && (type == 'f' || type == 'd') && rec->parent == "AnimationCurve" &&
        (rec->key == "KeyValueFloat" || rec->key == "KeyValueDouble")) {
      return curve_values(c.text(data, static_cast<size_t>(stored)), type, count, encoding, rec, refuse);
    }
    return true;
  }

  // A curve's values, inflated when stored with zlib: their steps, or a refusal for one that is not
  // finite (Assimp's converter would add keys without end).
  template <typename Refuse>
  bool curve_values(std::string_view raw, char type, uint64_t count, uint64_t encoding, FbxRecord* rec,
                    Refuse& refuse) {
    const uint64_t bytes = count * (type == 'd' ? 8 : 4);
    std::vector<unsigned char> inflated;
    if (count > kMaxCurveValues) return true;  // KeyTime's count refuses such a curve (animation_keys)
    if (encoding == 1) {
      inflated.resize(static_cast<size_t>(bytes));
      uLongf got = static_cast<uLongf>(bytes);
      if (uncompress(inflated.data(), &got, reinterpret_cast<const Bytef*>(raw.data()),
                     static_cast<uLong>(raw.size())) != Z_OK ||
          got != bytes)
        return true;  // Assimp fails on it too, with its own error
      raw = std::string_view(reinterpret_cast<const char*>(inflated.data()), inflated.size());
    } else if (encoding != 0 || raw.size() < bytes) {
      return true;
    }
    if (!curve_value_steps(raw, type, count, &rec->value_steps)) {
      return refuse("for an animation curve, and one of them is not finite");
    }
    return true;
  }
};

struct Open {
  size_t end;  // the record's end offset
  std::string key;
};

}  // namespace

Status walk_binary_fbx(std::string_view bytes, const std::string& path, const Limits& lim, FbxGraph* graph,
                       FbxCensus* census) {
  if (bytes.size() < kHeaderBytes) return Status::Ok();
  uint32_t version = 0;
  std::memcpy(&version, bytes.data() + kVersionAt, 4);  // little-endian hosts, as Assimp reads it
  const size_t w = version >= 7500 ? 8 : 4;
  const size_t sentinel = 3 * w + 1;
  Cursor c(bytes, kHeaderBytes);
  std::vector<Open> open;
  PropertyReader props{path, census};
  for (;;) {
    const size_t region_end = open.empty() ? bytes.size() : open.back().end - sentinel;
    if (!open.empty() && c.pos() >= region_end) {
      // The children end; the sentinel must be zeros and end exactly at the record's end.
      if (c.pos() != region_end || bytes.substr(region_end, sentinel).find_first_not_of('\0') != std::string::npos) {
        return Status::Ok();
      }
      c.seek(open.back().end);
      open.pop_back();
      continue;
    }
    if (open.empty() && c.pos() >= bytes.size()) return Status::Ok();
    const size_t start = c.pos();
    uint64_t end_offset = 0, prop_count = 0, prop_bytes = 0, name_len = 0;
    if (!c.word(w, region_end, &end_offset)) return Status::Ok();
    if (end_offset == 0) {
      if (open.empty()) return Status::Ok();  // the top-level list ends (the footer follows)
      continue;                               // Assimp skips a nested zero word
    }
    if (end_offset > region_end || end_offset < c.pos()) return Status::Ok();
    if (!c.word(w, region_end, &prop_count) || !c.word(w, region_end, &prop_bytes) ||
        !c.word(1, region_end, &name_len)) {
      return Status::Ok();
    }
    const size_t name_at = c.pos();
    if (!c.skip(name_len, region_end)) return Status::Ok();
    const size_t props_at = c.pos();
    if (prop_bytes > region_end - props_at) return Status::Ok();
    const size_t props_end = props_at + static_cast<size_t>(prop_bytes);
    FbxRecord rec;
    rec.key = c.text(name_at, static_cast<size_t>(name_len));
    rec.parent = open.empty() ? std::string_view() : std::string_view(open.back().key);
    rec.depth = static_cast<int64_t>(open.size()) + 1;
    for (uint64_t i = 0; i < prop_count; ++i) {
      if (!props.read(c, props_end, &rec, i == 0)) return props.refusal;
    }
    if (c.pos() != props_end) return Status::Ok();
    census->record_depth = std::max(census->record_depth, rec.depth);
    if (rec.depth > lim.node_depth) {
      return limit_exceeded("node_depth",
                            path + ": the FBX records nest too deeply (at byte " + std::to_string(start) + ")",
                            static_cast<double>(rec.depth));
    }
    graph->add(rec);
    if (c.pos() < end_offset) {
      if (end_offset - c.pos() < sentinel) return Status::Ok();
      open.push_back({static_cast<size_t>(end_offset), std::string(rec.key)});
    } else if (c.pos() != end_offset) {
      return Status::Ok();
    }
  }
}

}  // namespace meo::fbx
