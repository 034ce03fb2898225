// The records of an FBX file as the pre-scan sees them (meo/fbx/fbx_prescan.hpp, docs/LIMITS.md,
// "FBX files"): the binary and the ASCII walkers report each record to an FbxGraph, which keeps what
// Assimp will build from: Model objects, animation objects, their connections and curve keys.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "meo/fbx/fbx_prescan.hpp"

namespace meo::fbx {

// One record (binary) or element (ASCII): its key, the key of the record around it, its nesting
// (1 at the top), its first values (numbers in decimal, strings without quotes) and, when its
// first value is an array, the array's declared length (else -1).
struct FbxRecord {
  std::string_view key;
  std::string_view parent;
  int64_t depth = 0;
  std::vector<std::string> values;
  int64_t first_array = -1;
  // An AnimationCurve's KeyValueFloat / KeyValueDouble: the keys Assimp's converter adds between
  // neighbouring values more than 180 apart (one per further 180 degrees of the step).
  double value_steps = 0;
};

class FbxGraph {
 public:
  void add(const FbxRecord& r);
  // Walks the Model tree as Assimp's converter does (every path from the root, id 0) and sums the
  // curve keys per use; refuses past node_depth, max_fbx_nodes or animation_keys.
  Status finish(const std::string& path, const Limits& lim, FbxCensus* census) const;

 private:
  struct Link {
    std::string child, parent;
    bool object_link;  // "OO" (no property): what makes Model children
  };
  std::unordered_map<std::string, char> kind_;  // 'M' Model, 'C' curve, 'N' curve node, 'L' layer, 'S' stack
  std::unordered_map<std::string, double> curve_keys_;
  std::vector<Link> links_;
  std::string last_curve_;

  char kind(const std::string& id) const;  // 0 for an id that is no object of these kinds
  // finish()'s three checks: paths of Model links (copies, cycles), the tree walk (depth, nodes),
  // and the curve keys per use.
  Status count_model_paths(const std::string& path, const Limits& lim) const;
  Status walk_model_tree(const std::string& path, const Limits& lim, FbxCensus* census) const;
  Status count_curve_keys(const std::string& path, const Limits& lim, FbxCensus* census) const;
};

// The keys Assimp's converter adds between two neighbouring curve values `from` and `to`: one per
// further 180 of their step (FbxRecord::value_steps).
inline double assimp_added_keys(double from, double to) {
  return std::max(0.0, std::ceil(std::abs(to - from) / 180.0) - 1.0);
}

// An id as Assimp parses it: a decimal number normalised ("007" is "7"), else the text unquoted.
std::string fbx_id_text(std::string_view token);

// The walkers: each checks record nesting against node_depth and array lengths as it goes, reports
// every record to `graph`, and stops without an error where Assimp's tokenizer would fail.
Status walk_binary_fbx(std::string_view bytes, const std::string& path, const Limits& lim, FbxGraph* graph,
                       FbxCensus* census);
Status walk_ascii_fbx(std::string_view bytes, const std::string& path, const Limits& lim, FbxGraph* graph,
                      FbxCensus* census);

}  // namespace meo::fbx
