#include "grid/format_number.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

namespace exsim {
namespace {

TEST(FormatNumber, WholeNumbersAsAPersonWritesThem) {
  EXPECT_EQ(formatNumber(30), "30");
  EXPECT_EQ(formatNumber(120), "120");
  EXPECT_EQ(formatNumber(3600), "3600");
  EXPECT_EQ(formatNumber(0), "0");
  EXPECT_EQ(formatNumber(-2), "-2");
  EXPECT_EQ(formatNumber(1e7), "10000000");
  EXPECT_EQ(formatNumber(100000000000000.0), "100000000000000");
}

TEST(FormatNumber, FractionsAreTheShortestTextThatReadsBack) {
  EXPECT_EQ(formatNumber(0.05), "0.05");
  EXPECT_EQ(formatNumber(0.35), "0.35");
  EXPECT_EQ(formatNumber(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(formatNumber(1e-7), "1e-07");
  EXPECT_EQ(formatNumber(2.5e20), "2.5e+20");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(formatNumber(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(FormatNumber, EveryDoubleReadsBackExactly) {
  std::mt19937_64 rng(20);
  std::uniform_int_distribution<int> exponent(-30, 30);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  for (int i = 0; i < 20000; ++i) {
    const double v = std::ldexp(mantissa(rng), exponent(rng));
    EXPECT_EQ(std::strtod(formatNumber(v).c_str(), nullptr), v) << formatNumber(v);
  }
}

}  // namespace
}  // namespace exsim
