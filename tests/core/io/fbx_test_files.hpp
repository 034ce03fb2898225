// FBX files written in code for the FBX tests and the FBX fuzzer's seeds (docs/LIMITS.md, "FBX files"):
// one scene (a chain of LimbNode Models under the root, some of them turned by one curve each)
// written as ASCII FBX 7.4 or as binary FBX 7.4 (the node record format: 32-bit end offset,
// property count and property bytes, a name, typed properties, nested records closed by 13 zero
// bytes), plus a binary file whose records only nest.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace meo::fbx_test {

struct Value {
  // Binary types: kInt 'L', kInt32 'I', kDouble 'D', kString 'S', kInts 'l', kInts32 'i', kFloats 'f';
  // kRaw: property bytes as given.
  enum Kind { kInt, kInt32, kDouble, kString, kInts, kInts32, kFloats, kRaw } kind;
  int64_t i = 0;
  double d = 0;
  std::string s;
  std::vector<int64_t> ints;
  std::vector<double> floats;
};
inline Value I(int64_t v) { return {Value::kInt, v, 0, {}, {}, {}}; }
inline Value I32(int32_t v) { return {Value::kInt32, v, 0, {}, {}, {}}; }
inline Value D(double v) { return {Value::kDouble, 0, v, {}, {}, {}}; }
inline Value S(std::string v) { return {Value::kString, 0, 0, std::move(v), {}, {}}; }
inline Value Ints(std::vector<int64_t> v) { return {Value::kInts, 0, 0, {}, std::move(v), {}}; }
inline Value Ints32(std::vector<int64_t> v) { return {Value::kInts32, 0, 0, {}, std::move(v), {}}; }
inline Value Floats(std::vector<double> v) { return {Value::kFloats, 0, 0, {}, {}, std::move(v)}; }
inline Value Raw(std::string bytes) { return {Value::kRaw, 0, 0, std::move(bytes), {}, {}}; }

// Records as a tree: open, children, close.
class Writer {
 public:
  virtual ~Writer() = default;
  virtual void open(const std::string& key, const std::vector<Value>& values) = 0;
  virtual void close() = 0;
  virtual std::string object_name(const std::string& name, const std::string& cls) const = 0;
  virtual std::string finish() = 0;
  // The open record gets a scope even if it has no children ("{ }"; binary: the zero sentinel).
  virtual void scope() = 0;
  void leaf(const std::string& key, const std::vector<Value>& values) {
    open(key, values);
    close();
  }
};

class AsciiWriter : public Writer {
 public:
  AsciiWriter() { out_ << "; FBX 7.4.0 project file\n"; }
  void open(const std::string& key, const std::vector<Value>& values) override {
    child();
    indent();
    out_ << key << ": ";
    bool array = false;
    for (size_t k = 0; k < values.size(); ++k) {
      const Value& v = values[k];
      if (k) out_ << ", ";
      if (v.kind == Value::kInt || v.kind == Value::kInt32) out_ << v.i;
      if (v.kind == Value::kDouble) out_ << v.d;
      if (v.kind == Value::kString || v.kind == Value::kRaw) out_ << '"' << v.s << '"';
      if (v.kind == Value::kInts || v.kind == Value::kInts32 || v.kind == Value::kFloats) {
        const size_t n = v.kind == Value::kFloats ? v.floats.size() : v.ints.size();
        out_ << "*" << n << " {\n";
        indent();
        out_ << "\ta: ";
        for (size_t e = 0; e < n; ++e) {
          if (e) out_ << ",";
          if (v.kind != Value::kFloats) out_ << v.ints[e];
          if (v.kind == Value::kFloats) out_ << v.floats[e];
        }
        out_ << "\n";
        indent();
        out_ << "}";
        array = true;
      }
    }
    open_.push_back({false, array});
  }
  void close() override {
    const bool children = open_.back().children;
    open_.pop_back();
    if (children) {
      indent();
      out_ << "}";
    }
    out_ << "\n";
  }
  std::string object_name(const std::string& name, const std::string& cls) const override { return cls + "::" + name; }
  std::string finish() override { return out_.str(); }
  void scope() override { child(); }

 private:
  struct Open {
    bool children, array;
  };
  void child() {
    if (open_.empty() || open_.back().children) return;
    open_.back().children = true;
    out_ << " {\n";
  }
  void indent() {  // at most 8 tabs, so deep nesting stays linear
    for (size_t k = 0; k < open_.size() && k < 8; ++k) out_ << '\t';
  }
  std::ostringstream out_;
  std::vector<Open> open_;
};

class BinaryWriter : public Writer {
 public:
  BinaryWriter() {
    out_.assign("Kaydara FBX Binary  \0\x1a\0", 23);
    u32(7400);
  }
  void open(const std::string& key, const std::vector<Value>& values) override {
    if (!open_.empty()) open_.back().children = true;
    const size_t at = out_.size();
    u32(0);  // end offset, patched by close()
    u32(static_cast<uint32_t>(values.size()));
    u32(0);  // property bytes, patched below
    out_ += static_cast<char>(key.size());
    out_ += key;
    const size_t props = out_.size();
    for (const Value& v : values) property(v);
    patch(at + 8, static_cast<uint32_t>(out_.size() - props));
    open_.push_back({at, false});
  }
  void close() override {
    if (open_.back().children) out_.append(13, '\0');
    patch(open_.back().at, static_cast<uint32_t>(out_.size()));
    open_.pop_back();
  }
  std::string object_name(const std::string& name, const std::string& cls) const override {
    return name + std::string("\0\x01", 2) + cls;
  }
  void scope() override { open_.back().children = true; }
  std::string finish() override {
    out_.append(13, '\0');   // the top-level list ends
    out_.append(160, '\0');  // a footer of zeros
    return out_;
  }

  // Raw access for hostile shapes.
  std::string& bytes() { return out_; }

 private:
  struct Open {
    size_t at;
    bool children;
  };
  void u32(uint32_t v) {
    char b[4];
    std::memcpy(b, &v, 4);
    out_.append(b, 4);
  }
  void patch(size_t at, uint32_t v) { std::memcpy(&out_[at], &v, 4); }
  template <class T>
  void raw(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out_.append(b, sizeof(T));
  }
  void property(const Value& v) {
    switch (v.kind) {
      case Value::kInt:
        out_ += 'L';
        raw<int64_t>(v.i);
        break;
      case Value::kInt32:
        out_ += 'I';
        raw<int32_t>(static_cast<int32_t>(v.i));
        break;
      case Value::kInts32:
        out_ += 'i';
        u32(static_cast<uint32_t>(v.ints.size()));
        u32(0);
        u32(static_cast<uint32_t>(v.ints.size() * 4));
        for (int64_t e : v.ints) raw<int32_t>(static_cast<int32_t>(e));
        break;
      case Value::kDouble:
        out_ += 'D';
        raw<double>(v.d);
        break;
      case Value::kString:
        out_ += 'S';
        u32(static_cast<uint32_t>(v.s.size()));
        out_ += v.s;
        break;
      case Value::kInts:
        out_ += 'l';
        u32(static_cast<uint32_t>(v.ints.size()));
        u32(0);
        u32(static_cast<uint32_t>(v.ints.size() * 8));
        for (int64_t e : v.ints) raw<int64_t>(e);
        break;
      case Value::kRaw:
        out_ += v.s;
        break;
      case Value::kFloats:
        out_ += 'f';
        u32(static_cast<uint32_t>(v.floats.size()));
        u32(0);
        u32(static_cast<uint32_t>(v.floats.size() * 4));
        for (double e : v.floats) raw<float>(static_cast<float>(e));
        break;
    }
  }
  std::string out_;
  std::vector<Open> open_;
};

constexpr int64_t kSecond = 46186158000LL;  // FBX time units per second

inline void header(Writer& w) {
  w.open("FBXHeaderExtension", {});
  w.leaf("FBXHeaderVersion", {I32(1003)});
  w.leaf("FBXVersion", {I32(7400)});
  w.close();
}

// A chain of `depth` LimbNodes (10 cm apart, in centimetres), each linked `links` times to its
// parent, the first `animated` of them turned about Y by one curve of `keys` keys over a second.
inline std::string chain_scene(Writer& w, int depth, int animated, int keys, int links = 1) {
  auto p = [&](const std::string& name, const std::string& type, std::vector<Value> rest) {
    std::vector<Value> v{S(name), S(type), S(""), S("A")};
    for (auto& r : rest) v.push_back(std::move(r));
    w.leaf("P", v);
  };
  header(w);
  w.open("GlobalSettings", {});
  w.leaf("Version", {I32(1000)});
  w.open("Properties70", {});
  w.leaf("P", {S("UnitScaleFactor"), S("double"), S("Number"), S(""), D(1)});
  w.leaf("P", {S("TimeMode"), S("enum"), S(""), S(""), I32(6)});
  w.close();
  w.close();
  w.open("Objects", {});
  for (int k = 0; k < depth; ++k) {
    w.open("Model", {I(1000 + k), S(w.object_name("J" + std::to_string(k), "Model")), S("LimbNode")});
    w.leaf("Version", {I32(232)});
    w.open("Properties70", {});
    p("Lcl Translation", "Lcl Translation", {D(0), D(k == 0 ? 100 : 10), D(0)});
    w.close();
    w.close();
  }
  std::vector<int64_t> times;
  std::vector<double> values;
  for (int k = 0; k < keys; ++k) {
    times.push_back(keys > 1 ? kSecond * k / (keys - 1) : 0);
    values.push_back(90.0 * k / std::max(1, keys - 1));
  }
  if (animated > 0) {
    w.open("AnimationStack", {I(1), S(w.object_name("Take 001", "AnimStack")), S("")});
    w.open("Properties70", {});
    w.leaf("P", {S("LocalStop"), S("KTime"), S("Time"), S(""), I(kSecond)});
    w.close();
    w.close();
    w.open("AnimationLayer", {I(2), S(w.object_name("BaseLayer", "AnimLayer")), S("")});
    w.scope();
    w.close();
    for (int k = 0; k < animated; ++k) {
      w.open("AnimationCurveNode", {I(500000 + k), S(w.object_name("R", "AnimCurveNode")), S("")});
      w.open("Properties70", {});
      p("d|X", "Number", {D(0)});
      p("d|Y", "Number", {D(0)});
      p("d|Z", "Number", {D(0)});
      w.close();
      w.close();
      w.open("AnimationCurve", {I(700000 + k), S(w.object_name("", "AnimCurve")), S("")});
      w.leaf("Default", {D(0)});
      w.leaf("KeyVer", {I32(4008)});
      w.leaf("KeyTime", {Ints(times)});
      w.leaf("KeyValueFloat", {Floats(values)});
      w.leaf("KeyAttrFlags", {Ints32({8452})});
      w.leaf("KeyAttrDataFloat", {Floats({0, 0, 0, 0})});
      w.leaf("KeyAttrRefCount", {Ints32({keys})});
      w.close();
    }
  }
  w.close();
  w.open("Connections", {});
  for (int k = 0; k < depth; ++k) {
    for (int l = 0; l < links; ++l) w.leaf("C", {S("OO"), I(1000 + k), I(k == 0 ? 0 : 1000 + k - 1)});
  }
  if (animated > 0) w.leaf("C", {S("OO"), I(2), I(1)});
  for (int k = 0; k < animated; ++k) {
    w.leaf("C", {S("OO"), I(500000 + k), I(2)});
    w.leaf("C", {S("OP"), I(500000 + k), I(1000 + k), S("Lcl Rotation")});
    w.leaf("C", {S("OP"), I(700000 + k), I(500000 + k), S("d|Y")});
  }
  w.close();
  return w.finish();
}

inline std::string ascii_chain(int depth, int animated = 1, int keys = 2, int links = 1) {
  AsciiWriter w;
  return chain_scene(w, depth, animated, keys, links);
}
inline std::string binary_chain(int depth, int animated = 1, int keys = 2, int links = 1) {
  BinaryWriter w;
  return chain_scene(w, depth, animated, keys, links);
}

// Binary records nested `depth` deep under Objects (no Model chain at all).
inline std::string binary_nesting(int depth) {
  BinaryWriter w;
  header(w);
  for (int k = 0; k < depth; ++k) w.open(k == 0 ? "Objects" : "N", {});
  for (int k = 0; k < depth; ++k) w.close();
  return w.finish();
}

// ASCII braces nested `depth` deep.
inline std::string ascii_nesting(int depth) {
  AsciiWriter w;
  header(w);
  for (int k = 0; k < depth; ++k) w.open(k == 0 ? "Objects" : "N", {I(k)});
  for (int k = 0; k < depth; ++k) w.close();
  return w.finish();
}

}  // namespace meo::fbx_test
