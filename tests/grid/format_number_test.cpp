#include "grid/format_number.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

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

// formatFixed must write what the "%.6f" it replaced in the CSVs wrote, byte for byte.
TEST(FormatFixed, WritesWhatPrintfWrites) {
  auto printfFixed = [](double v, int digits) {
    char buf[400];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return std::string(buf);
  };
  std::mt19937_64 rng(11);
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.5e-6,
                                1.5e-6,
                                2.5e-6,
                                0.0000005,
                                0.1234565,
                                1e300,
                                -1e-300,
                                123456.7890125,
                                3.0e-7,
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity()};
  for (int k = 0; k < 20000; ++k) {
    // Poses, times and speeds of a run, and raw bit patterns (every magnitude).
    values.push_back(std::uniform_real_distribution<double>(-200.0, 200.0)(rng));
    values.push_back(static_cast<double>(rng() % 100000000) / 1e6);  // exact ties at 7 digits
    const std::uint64_t bits = rng();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    if (!std::isnan(d)) values.push_back(d);
  }
  for (const double v : values)
    for (const int digits : {0, 3, 6})
      ASSERT_EQ(formatFixed(v, digits), printfFixed(v, digits)) << v << " " << digits;
}

}  // namespace
}  // namespace exsim
