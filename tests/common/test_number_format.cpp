// The one number formatter (common/number_format.hpp) must write what printf
// wrote before it: committed results, summaries and model keys are compared
// as text, so every precision in use is compared with printf's here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "rmpcatch/common/number_format.hpp"
#include "rmpcatch/common/rng.hpp"

using rmpcatch::formatFixed;
using rmpcatch::formatNumber;
using rmpcatch::formatShortest;

namespace {

std::string printfG(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

std::string printfF(double x, int decimals) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

const double kSpecial[] = {0.0, -0.0, 1.0, -1.0, 0.1, 1e-5, 1e-4, 123456789.0, 1234567890.0, 12345678901.0,
                           9999999999.5, 0.000123456789012, 1e300, -1e-300, 4.9e-324, 2.2250738585072014e-308,
                           std::numeric_limits<double>::max(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(), 0.5, 2.5, 1.00000000005, 8.62, 4.184287874,
                           0.05, 0.15, 0.25, 0.35, 1.005, 2.675, 99.95, 0.045};

/// Random magnitudes and mantissas, including values that round at the last digit.
template <class F>
void forRandomValues(F&& f) {
  rmpcatch::Rng rng(42);
  for (int i = 0; i < 100000; ++i) {
    const double m = rng.uniform(-1.0, 1.0);
    const double e = std::floor(rng.uniform(-30.0, 30.0));
    f(m * std::pow(10.0, e));
  }
}

}  // namespace

TEST(NumberFormat, FormatNumberIsPrintfG) {
  for (int digits : {9, 10, 12, 17}) {
    for (double x : kSpecial) EXPECT_EQ(formatNumber(x, digits), printfG(x, digits)) << x << " %." << digits << "g";
    forRandomValues([&](double x) { ASSERT_EQ(formatNumber(x, digits), printfG(x, digits)) << x; });
  }
  EXPECT_EQ(formatNumber(std::nan(""), 10), "nan");
  EXPECT_EQ(formatNumber(-std::nan(""), 10), "nan");
}

TEST(NumberFormat, AppendNumberAppends) {
  std::string s = "x=";
  rmpcatch::appendNumber(s, 0.1, 10);
  rmpcatch::appendNumber(s, std::nan(""), 10);
  EXPECT_EQ(s, "x=0.1nan");
}

TEST(NumberFormat, FormatFixedIsPrintfF) {
  for (int decimals : {0, 1, 2, 3}) {
    for (double x : kSpecial) {
      if (std::isfinite(x)) {
        EXPECT_EQ(formatFixed(x, decimals), printfF(x, decimals)) << x << " %." << decimals << "f";
      }
    }
    forRandomValues([&](double x) { ASSERT_EQ(formatFixed(x, decimals), printfF(x, decimals)) << x; });
  }
}

TEST(NumberFormat, FormatShortestReadsBack) {
  for (double x : kSpecial) {
    if (std::isfinite(x)) {
      EXPECT_EQ(std::strtod(formatShortest(x).c_str(), nullptr), x) << x;
    }
  }
  EXPECT_EQ(formatShortest(1.0), "1");
  EXPECT_EQ(formatShortest(0.1), "0.1");
  forRandomValues([&](double x) { ASSERT_EQ(std::strtod(formatShortest(x).c_str(), nullptr), x); });
}
