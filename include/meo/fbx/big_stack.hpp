// Assimp's FBX importer recurses per record nesting level and per node level, and frees its scene
// recursively (docs/LIMITS.md, "FBX files"); the FBX reader therefore runs it on a thread of its own whose
// stack is sized from the pre-scan, so the caller's stack (a 1 MiB worker thread) never matters.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

#include "meo/core/status.hpp"

namespace meo::fbx {

// The stack for a file whose records nest `record_depth` deep and whose Models chain `model_depth`
// deep: 256 MiB (address space; pages are committed only as they are used) and 64 KiB per level.
std::size_t assimp_stack_bytes(int64_t record_depth, int64_t model_depth);

// Runs `body` on a new thread with a stack of `stack_bytes` and waits for it. `body` must not
// throw (an exception it lets out is caught and returned as kInternal). Errors: the thread cannot be
// started (kOutOfRange naming the stack size).
Status run_on_big_stack(std::size_t stack_bytes, const std::function<void()>& body);

}  // namespace meo::fbx
