#include "meo/core/bvh/bvh_numbers.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace meo {
namespace {

// "[-]D+[.D+]" with at most 15 digits in all, read as an integer over a power of ten: both are exact
// doubles and one division is correctly rounded, so this is from_chars's value, bit for bit (the
// exact fast path of decimal conversion). False for anything else, which from_chars then reads.
bool parse_plain_decimal(std::string_view s, double* out) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  size_t i = 0;
  const bool negative = !s.empty() && s[0] == '-';
  if (negative) ++i;
  long long m = 0;
  int digits = 0, fraction = -1;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (c >= '0' && c <= '9') {
      if (++digits > 15) return false;
      m = m * 10 + (c - '0');
      if (fraction >= 0) ++fraction;
    } else if (c == '.' && fraction < 0 && digits > 0) {
      fraction = 0;
    } else {
      return false;
    }
  }
  if (digits == 0 || fraction == 0) return false;
  const double v = static_cast<double>(m) / kPow10[fraction < 0 ? 0 : fraction];
  *out = negative ? -v : v;
  return true;
}

// Writes |r| as "I.FFFFFF" at p with the zeros at the end of the fraction trimmed (r: v * 10^6,
// rounded); returns the end.
char* put_micro(char* p, long long r) {
  char buf[32];
  char* end = buf + sizeof buf;
  char* q = end;
  const bool negative = r < 0;
  unsigned long long u = negative ? 0ULL - static_cast<unsigned long long>(r) : static_cast<unsigned long long>(r);
  int frac = static_cast<int>(u % 1000000);
  u /= 1000000;
  if (frac != 0) {
    int digits = 6;
    while (frac % 10 == 0) {
      frac /= 10;
      --digits;
    }
    for (int i = 0; i < digits; ++i, frac /= 10) *--q = static_cast<char>('0' + frac % 10);
    *--q = '.';
  }
  do {
    *--q = static_cast<char>('0' + u % 10);
    u /= 10;
  } while (u != 0);
  if (negative) *--q = '-';
  return std::copy(q, end, p);
}

}  // namespace

bool parse_bvh_number(std::string_view s, double* out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (parse_plain_decimal(s, out)) return true;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, *out);
  return ec == std::errc() && ptr == end;
}

char* put_bvh_number(char* p, double v) {
  if (std::abs(v) < 5e-7) v = 0.0;  // avoid "-0.000000"
  if (std::abs(v) >= 1e15) {
    // Fixed notation would need hundreds of digits; exponent form reads back exactly.
    auto [ptr, ec] = std::to_chars(p, p + kBvhNumberBytes, v, std::chars_format::general, 17);
    return ec == std::errc() ? ptr : p;
  }
  // The fast path: below 10^6, v * 10^6 is within 10^-4 of the exact product, so unless that lies
  // near a half it rounds as to_chars's fixed 6 digits would; the text is the same either way.
  if (std::abs(v) < 1e6) {
    const double r = v * 1e6;
    const double half = std::abs(r - std::trunc(r)) - 0.5;
    if (std::abs(half) > 1e-3) {
      const long long rounded = std::llround(r);
      if (rounded != 0) return put_micro(p, rounded);
    }
  }
  auto [ptr, ec] = std::to_chars(p, p + kBvhNumberBytes, v, std::chars_format::fixed, 6);
  if (ec != std::errc()) return p;
  // Trim trailing zeros to keep files small ("12.500000" -> "12.5").
  char* end = ptr;
  char* dot = std::find(p, end, '.');
  if (dot != end) {
    while (end > dot + 1 && end[-1] == '0') --end;
    if (end == dot + 1) end = dot;
  }
  return end;
}

}  // namespace meo
