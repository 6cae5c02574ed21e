// fmtDouble, the number format of results.csv, series.csv and the campaign
// tables, must stay printf's "%.10g": committed results are compared as text.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "rmpcatch/common/rng.hpp"
#include "rmpcatch/experiments/output.hpp"

using rmpcatch::experiments::fmtDouble;

namespace {

std::string printfG10(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

}  // namespace

TEST(OutputFormat, FmtDoubleIsPrintfG10) {
  const double special[] = {0.0, -0.0, 1.0, -1.0, 0.1, 1e-5, 1e-4, 123456789.0, 1234567890.0, 12345678901.0,
                            9999999999.5, 0.000123456789012, 1e300, -1e-300, 4.9e-324, 2.2250738585072014e-308,
                            std::numeric_limits<double>::max(), std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(), 0.5, 2.5, 1.00000000005, 8.62, 4.184287874};
  for (double x : special) EXPECT_EQ(fmtDouble(x), printfG10(x)) << x;
  EXPECT_EQ(fmtDouble(std::nan("")), "nan");
  // Random magnitudes and mantissas, including values that round at the 10th digit.
  rmpcatch::Rng rng(42);
  for (int i = 0; i < 200000; ++i) {
    const double m = rng.uniform(-1.0, 1.0);
    const double e = std::floor(rng.uniform(-30.0, 30.0));
    const double x = m * std::pow(10.0, e);
    ASSERT_EQ(fmtDouble(x), printfG10(x)) << x;
  }
}
