// The one translation unit holding tinygltf's implementation (header-only library; configured in
// gltf_internal.hpp: no image decoding or encoding).
#define TINYGLTF_IMPLEMENTATION
#include "gltf_internal.hpp"
