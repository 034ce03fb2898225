// libFuzzer target for the BVH parser: any input must give a motion or an error, never a crash,
// a hang or an unbounded allocation.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "meo/core/bvh/bvh_reader.hpp"
#include "meo/core/bvh/bvh_writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  meo::BvhReadOptions o;
  o.max_frames = 100000;
  auto m = meo::read_bvh_string(std::string_view(reinterpret_cast<const char*>(data), size), o, "fuzz");
  if (m.ok()) {
    // Whatever parses must also write and parse back.
    const std::string text = meo::write_bvh_string(*m);
    meo::BvhReadOptions back;
    back.unit_scale = m->source_unit_scale();
    auto again = meo::read_bvh_string(text, back, "fuzz-rewritten");
    if (!again.ok()) __builtin_trap();
  }
  return 0;
}
