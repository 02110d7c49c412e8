// The one way numbers become text: significant digits exactly as printf's %g, the shortest
// exact text, and decimals without trailing zeros.
#include <phigs/number_text.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

using namespace phigs;

TEST(NumberText, SignificantDigitsAreWhatPrintfGGives) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> mantissa(-10, 10);
  std::uniform_int_distribution<int> exponent(-320, 308);
  for (int i = 0; i < 20000; ++i) {
    const double v = mantissa(random) * std::pow(10.0, exponent(random));
    for (int digits : {6, 9, 15, 17}) {
      char expected[64];
      std::snprintf(expected, sizeof expected, "%.*g", digits, v);
      ASSERT_EQ(significantText(v, digits), expected) << v << " with " << digits;
    }
  }
  EXPECT_EQ(significantText(1.0 / 3.0), "0.333333");
  EXPECT_EQ(significantText(1e6), "1e+06");
  EXPECT_EQ(significantText(-0.0), "-0");
  EXPECT_EQ(significantText(std::numeric_limits<double>::infinity()), "inf");
}

TEST(NumberText, ExactTextReadsBackAsTheSameDouble) {
  std::mt19937_64 random(11);
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t bits = random();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    ASSERT_EQ(std::strtod(exactText(v).c_str(), nullptr), v) << exactText(v);
  }
  EXPECT_EQ(exactText(0.1), "0.1");
  EXPECT_EQ(exactText(1e-300), "1e-300");
}

TEST(NumberText, DecimalsDropTrailingZerosAndTheSignOfZero) {
  EXPECT_EQ(decimalText(1.5, 3), "1.5");
  EXPECT_EQ(decimalText(2.0, 3), "2");
  EXPECT_EQ(decimalText(0.1254, 3), "0.125");
  EXPECT_EQ(decimalText(-0.0001, 3), "0");
  EXPECT_EQ(decimalText(-12.25, 1), "-12.2");  // round half to even, as printf
  EXPECT_EQ(decimalText(100.0, 0), "100");
  EXPECT_EQ(decimalText(1e300, 3).size(), 301u);
}
