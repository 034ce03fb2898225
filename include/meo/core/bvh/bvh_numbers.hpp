// The numbers of BVH text: reading one value and writing one (docs/FORMATS.md, "Numbers in BVH
// text"). Both are exact: a value reads as std::from_chars reads it, bit for bit, and is written
// as std::to_chars writes it with 6 decimals, with the zeros at the end of the fraction trimmed.
#pragma once

#include <cstddef>
#include <string_view>

namespace meo {

// Reads one number (an optional leading '+' allowed); false unless the whole text is a number.
// Plain decimals of up to 15 digits take an exact fast path, everything else std::from_chars.
bool parse_bvh_number(std::string_view text, double* out);

// At most this many bytes per written number.
constexpr size_t kBvhNumberBytes = 32;

// Writes v at p (room for kBvhNumberBytes) and returns the end: fixed notation with at most 6
// decimals and no zeros at the end of the fraction, "0" for |v| < 5e-7, and the shortest exact
// exponent form from 10^15 up.
char* put_bvh_number(char* p, double v);

}  // namespace meo
