// Numbers are formatted in one place (controller/number_format.h), with
// std::to_chars: the bytes must be printf's, which every committed result
// and message was written with, and the shortest form must read back.
#include "controller/number_format.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace vfsim {
namespace {

std::string Printf(const char* format, double v) {
  char b[512];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

std::vector<double> Values() {
  std::vector<double> v = {0.0, -0.0, 1.0, -1.0, 0.5, 0.1, 0.2 + 0.1, 1e-300, 5e-324, 1e300, 1.7976931348623157e308,
                           123456789012345680.0, 0.00012, 0.000012, 2.5, 3.5, -2.5, 0.125, 9.9999999999e-5,
                           std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-10, 10);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int i = 0; i < 20000; ++i) v.push_back(mantissa(rng) * std::pow(10.0, exponent(rng)));
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int i = 0; i < 5000; ++i) {  // any bit pattern that is a finite double
    std::uint64_t b = bits(rng);
    double d;
    std::memcpy(&d, &b, sizeof d);
    if (std::isfinite(d)) v.push_back(d);
  }
  return v;
}

TEST(NumberFormat, FixedAndSignificantGivePrintfsBytes) {
  for (double v : Values()) {
    for (int n : {0, 1, 2, 3, 4, 5, 10}) {
      const std::string f = "%." + std::to_string(n) + "f", g = "%." + std::to_string(n) + "g";
      if (std::abs(v) < 1e30) {
        ASSERT_EQ(Fixed(v, n), Printf(f.c_str(), v)) << f << " of " << Printf("%.17g", v);
      }
      ASSERT_EQ(Significant(v, n == 0 ? 1 : n), Printf(("%." + std::to_string(n == 0 ? 1 : n) + "g").c_str(), v))
          << g << " of " << Printf("%.17g", v);
    }
    ASSERT_EQ(Significant(v), Printf("%g", v));
    if (std::abs(v) < 1e30) {
      ASSERT_EQ(SignedFixed(v, 2), Printf("%+.2f", v));
    }
  }
  EXPECT_EQ(Fixed(1e300, 2).size(), 301u + 3u) << "no buffer too small for the largest numbers";
  EXPECT_EQ(Fixed(-1.7976931348623157e308, 30).size(), 1u + 309u + 1u + 30u);
}

TEST(NumberFormat, ShortestDecimalReadsBackAsTheSameDouble) {
  for (double v : Values()) {
    const std::string s = ShortestDecimal(v);
    ASSERT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
    // The shortest of %.15g .. %.17g that does.
    const std::string p15 = Printf("%.15g", v), p16 = Printf("%.16g", v);
    const std::string expect = std::strtod(p15.c_str(), nullptr) == v   ? p15
                               : std::strtod(p16.c_str(), nullptr) == v ? p16
                                                                        : Printf("%.17g", v);
    ASSERT_EQ(s, expect);
  }
  EXPECT_EQ(ShortestDecimal(0.1), "0.1");
  EXPECT_EQ(ShortestDecimal(0.1 + 0.2), "0.30000000000000004");
}

TEST(NumberFormat, ColumnsPadLikePrintf) {
  EXPECT_EQ(LeftAligned("pivot", 8), "pivot   ");
  EXPECT_EQ(RightAligned(Fixed(3.14159, 4), 9), Printf("%9.4f", 3.14159));
  EXPECT_EQ(RightAligned("toolongforit", 4), "toolongforit");
}

}  // namespace
}  // namespace vfsim

namespace vfsim {
namespace {

// ticks.csv's numbers: the shortest text that reads back as exactly the
// same double, over values of every magnitude and sign, and the edges.
TEST(NumberFormat, RoundTripTextReadsBackToTheSameDouble) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-300, 300);
  std::vector<double> values{0.0, -0.0, 1.0, 0.1, 1.0 / 3, 5e-324, 1.7976931348623157e308, -2.2250738585072014e-308,
                             std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (int i = 0; i < 100000; ++i) values.push_back(std::ldexp(mantissa(rng), exponent(rng) / 10));
  for (int i = 0; i < 100000; ++i) values.push_back(mantissa(rng) * std::pow(10.0, exponent(rng)));
  char buf[32];
  std::size_t longest = 0;
  for (const double v : values) {
    char* end = RoundTripTo(buf, buf + sizeof buf, v);
    longest = std::max(longest, static_cast<std::size_t>(end - buf));
    *end = '\0';
    const double back = std::strtod(buf, nullptr);
    ASSERT_EQ(std::memcmp(&back, &v, sizeof v), 0) << buf;  // bit for bit, -0 included
  }
  EXPECT_LE(longest, 24u);  // the tick log's buffer holds any value
  char* end = RoundTripTo(buf, buf + sizeof buf, 0.1);
  EXPECT_EQ(std::string(buf, end), "0.1");  // shortest: no trailing digits
  end = RoundTripTo(buf, buf + sizeof buf, std::nan(""));
  EXPECT_EQ(std::string(buf, end), "nan");
}

}  // namespace
}  // namespace vfsim
