// BVH numbers: the reader's fast path gives std::from_chars's value bit for bit, and the writer's
// text is std::to_chars's fixed 6 decimals with the zeros at the end trimmed, on millions of values.
#include "meo/core/bvh/bvh_numbers.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

namespace meo {
namespace {

double from_chars_value(const std::string& s, bool* ok) {
  std::string_view v(s);
  if (!v.empty() && v.front() == '+') v.remove_prefix(1);
  double d = 0;
  auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), d);
  *ok = ec == std::errc() && ptr == v.data() + v.size();
  return d;
}

// The writer's reference: to_chars fixed with 6 decimals, zeros at the end of the fraction trimmed.
std::string to_chars_text(double v) {
  if (std::abs(v) < 5e-7) v = 0.0;
  char buf[400];
  auto [ptr, ec] = std::abs(v) >= 1e15 ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17)
                                       : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 6);
  EXPECT_EQ(ec, std::errc());
  std::string s(buf, ptr);
  if (std::abs(v) < 1e15 && s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

std::string put_text(double v) {
  char buf[kBvhNumberBytes];
  return std::string(buf, put_bvh_number(buf, v));
}

// Decimal text the way mocap files write it: fixed decimals, random digit counts, signs.
std::string random_decimal(std::mt19937_64& g) {
  char buf[64];
  switch (g() % 3) {
    case 0:
      std::snprintf(buf, sizeof buf, "%.6f", (static_cast<double>(g() % 2000000000) - 1e9) / 1e6 * (g() % 2 ? 1 : 997));
      break;
    case 1: {
      const double v =
          (static_cast<double>(static_cast<int64_t>(g() % (1ULL << 50))) - static_cast<double>(1ULL << 49)) /
          static_cast<double>(1ULL << (g() % 40));
      std::snprintf(buf, sizeof buf, "%.*f", static_cast<int>(g() % 16), v);
      break;
    }
    default: {
      std::string t = g() % 2 ? "-" : "";
      const int digits = 1 + static_cast<int>(g() % 15),
                fraction = static_cast<int>(g() % static_cast<unsigned>(digits));
      for (int i = 0; i < digits; ++i) {
        if (fraction > 0 && i == digits - fraction) t += '.';
        t += static_cast<char>('0' + g() % 10);
      }
      return t;
    }
  }
  return buf;
}

TEST(BvhNumbers, ReadsAsFromCharsBitForBit) {
  std::mt19937_64 g(20261224);
  for (int n = 0; n < 2000000; ++n) {
    const std::string s = random_decimal(g);
    bool ok = false;
    const double want = from_chars_value(s, &ok);
    double got = 0;
    ASSERT_EQ(parse_bvh_number(s, &got), ok) << s;
    ASSERT_EQ(std::memcmp(&got, &want, sizeof got), 0) << s << ": " << got << " vs " << want;
  }
}

TEST(BvhNumbers, OtherFormsGoThroughFromChars) {
  for (const char* s : {"+1.5", "-0", "0", "1e5", "-2.5E-3", "1234567890123456789", "0.12345678901234567", "1.", ".5",
                        "-.5", "007", "-0.000000"}) {
    bool ok = false;
    const double want = from_chars_value(s, &ok);
    double got = 0;
    EXPECT_EQ(parse_bvh_number(s, &got), ok) << s;
    if (ok) EXPECT_EQ(std::memcmp(&got, &want, sizeof got), 0) << s;
  }
  for (const char* s : {"", "-", "+", "1.2.3", "1,5", "abc", "1 2", "--1", "+-"}) {
    double got = 0;
    bool ok = false;
    from_chars_value(s, &ok);
    EXPECT_EQ(parse_bvh_number(s, &got), ok) << "'" << s << "'";
  }
  double minus_zero = 1;
  ASSERT_TRUE(parse_bvh_number("-0.0", &minus_zero));
  EXPECT_TRUE(std::signbit(minus_zero));
}

TEST(BvhNumbers, WritesAsToCharsFixedSix) {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> angle(-360.0, 360.0), wide(-1e7, 1e7);
  for (int n = 0; n < 2000000; ++n) {
    double v;
    switch (n % 4) {
      case 0:
        v = angle(g);
        break;
      case 1:
        v = wide(g);
        break;
      case 2:  // halfway cases of the sixth decimal, and their neighbours
        v = (static_cast<double>(static_cast<int64_t>(g() % 2000000001)) - 1e9) * 5e-7;
        if (g() % 2) v = std::nextafter(v, g() % 2 ? 1e300 : -1e300);
        break;
      default:
        v = std::ldexp(angle(g), static_cast<int>(g() % 120) - 60);
    }
    ASSERT_EQ(put_text(v), to_chars_text(v)) << v;
  }
  for (double v : {0.0, -0.0, 4.9e-7, -4.9e-7, 5e-7, 1e15, -3.5e20, 999999.9999995, 0.5, -12.5}) {
    EXPECT_EQ(put_text(v), to_chars_text(v)) << v;
  }
}

}  // namespace
}  // namespace meo
