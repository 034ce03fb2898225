// What a BVH file can hold, checked by the writer whatever reader or host made the motion
// (docs/LIMITS.md, "What meo writes, meo reads"): a motion that meo writes is one that meo reads back.
#pragma once

#include <string>
#include <string_view>

#include "meo/core/skeleton.hpp"
#include "meo/core/status.hpp"

namespace meo {

// Why `name` cannot be a BVH joint name as written, or nullptr when it can: empty, a control
// character or a brace, or a leading/trailing blank (the reader trims them).
const char* bvh_name_problem(std::string_view name);

// `name` with every character a BVH joint name cannot hold replaced by '_' and blanks trimmed ("joint"
// when nothing is left): for readers of formats whose names are free text (glTF, FBX).
std::string bvh_safe_name(std::string_view name);

// The skeleton's layout as the BVH reader would accept it: at least one joint; joint 0 is the root
// (parent -1, not an End Site) and every other joint has an earlier parent; End Sites have no channels
// and no children; at most 6 channels a joint, none listed twice; names that bvh_name_problem accepts
// and that stay unique once the reader has named the End Sites ("<parent>_End", "<parent>_End2").
// Errors: kInvalidArgument naming the joint and the problem, prefixed with `what`.
Status check_bvh_layout(const Skeleton& skeleton, const std::string& what);

}  // namespace meo
