// A pass over an FBX file's records before Assimp reads it (docs/LIMITS.md, "FBX files"). Assimp's FBX
// importer recurses once per record nesting level and once per Model level of the Connections
// graph, reserves arrays by their declared length, and expands every path through the graph, so a
// hostile file crashes it or exhausts memory before meo sees a scene. This pass walks the records
// iteratively (binary FBX: the node record tree; ASCII FBX: its tokens and braces, the way Assimp's
// tokenizer splits them), and checks what Assimp would build against meo's limits.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "meo/core/limits.hpp"
#include "meo/core/status.hpp"

namespace meo::fbx {

// What the pass measured, for the refusals and for sizing the thread Assimp runs on.
struct FbxCensus {
  int64_t record_depth = 0;  // deepest record nesting (a top-level record is 1)
  int64_t model_depth = 0;   // deepest Model under the scene's root through "OO" connections
  int64_t nodes = 0;         // Model instances Assimp would make (a Model once per path from the root)
  double keys = 0;           // animation keys: each curve's keys once per stack that uses it
  double array_bytes = 0;    // bytes of every array once decoded
};

// Fixed bound on the decoded arrays of one file (docs/LIMITS.md, "FBX files"): the 1 GiB file cap times
// two, so an uncompressed file always passes and a zlib bomb does not.
constexpr double kMaxFbxArrayBytes = 2.0 * (std::uint64_t{1} << 30);

// The Model instances allowed: as read_fbx_with_assimp bounds the scene's nodes, 16 per joint of
// the joints limit and 1024 more (helpers, meshes, pivots).
int64_t max_fbx_nodes(const Limits& lim);

// Checks `bytes` (a binary or an ASCII FBX) against `lim`: record nesting and Model depth against
// node_depth, Model instances against max_fbx_nodes (named as the joints limit), keys against
// animation_keys, and array lengths against what the file holds (an ASCII "*N" above the values
// that follow, a binary length that does not fit its data, decoded arrays past kMaxFbxArrayBytes).
// A refusal names `path` and the limit (kOutOfRange) or the array (kParseError). Records it cannot
// follow are left to Assimp, which stops at the same place with its own message. Fills `census`.
Status prescan_fbx(std::string_view bytes, const std::string& path, const Limits& lim, FbxCensus* census);

}  // namespace meo::fbx
