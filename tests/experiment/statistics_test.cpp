// The paired-comparison statistics of the report (issue 17 section 4) against values computed
// by hand or known from tables.
#include "experiment/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace exsim {
namespace {

TEST(NormalQuantile, MatchesTableValues) {
  EXPECT_NEAR(normalQuantile(0.5), 0.0, 1e-12);
  EXPECT_NEAR(normalQuantile(0.975), 1.959963984540054, 1e-9);
  EXPECT_NEAR(normalQuantile(0.05), -1.644853626951472, 1e-9);
  EXPECT_NEAR(normalQuantile(1e-6), -4.753424308822899, 1e-8);
}

TEST(HolmAdjust, StepsDownAndNeverFallsAlongTheOrder) {
  // Sorted 0.005, 0.01, 0.03, 0.04 -> x4, x3, x2, x1 = 0.02, 0.03, 0.06, 0.04 -> max so far.
  const std::vector<double> adj = holmAdjust({0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(adj.size(), 4u);
  EXPECT_DOUBLE_EQ(adj[0], 0.03);
  EXPECT_DOUBLE_EQ(adj[1], 0.06);
  EXPECT_DOUBLE_EQ(adj[2], 0.06);
  EXPECT_DOUBLE_EQ(adj[3], 0.02);
  EXPECT_DOUBLE_EQ(holmAdjust({0.6, 0.7})[0], 1.0);  // capped at 1
  EXPECT_TRUE(holmAdjust({}).empty());
}

TEST(WilsonInterval, EightOfTen) {
  const Proportion p = wilsonInterval(8, 10);
  EXPECT_DOUBLE_EQ(p.estimate, 0.8);
  EXPECT_NEAR(p.lo, 0.4902, 5e-4);
  EXPECT_NEAR(p.hi, 0.9433, 5e-4);
  const Proportion none = wilsonInterval(0, 20);
  EXPECT_NEAR(none.lo, 0.0, 1e-12);
  EXPECT_GT(none.hi, 0.1);  // zero of 20 does not prove the rate is zero
  EXPECT_LT(none.hi, 0.2);
}

TEST(SignTestPower, TenPairsAtEightyPercent) {
  // n = 10, alpha = 0.05 one-sided: P(X >= 9 | 1/2) = 11/1024 <= 0.05 < P(X >= 8) = 56/1024,
  // so 9 of 10 must hold; at p = 0.8 that happens with 10 * 0.8^9 * 0.2 + 0.8^10.
  const double expected = 10 * std::pow(0.8, 9) * 0.2 + std::pow(0.8, 10);
  EXPECT_NEAR(signTestPower(10, 0.8), expected, 1e-12);
  EXPECT_NEAR(signTestPower(10, 0.5), 11.0 / 1024.0, 1e-12);  // the level when there is no effect
  const int n = startsForPower(0.8);
  ASSERT_GT(n, 10);
  EXPECT_GE(signTestPower(n, 0.8), 0.8);
  for (int m = 1; m < n; ++m) EXPECT_LT(signTestPower(m, 0.8), 0.8) << m;
  EXPECT_EQ(startsForPower(0.5), -1);  // no effect: no number of starts is enough
}

TEST(PairedBootstrap, ConstantDifferenceAndNormalCoverage) {
  const PairedDifference c = pairedBootstrap({3, 4, 5}, {1, 2, 3}, 1);
  EXPECT_DOUBLE_EQ(c.mean, 2.0);
  EXPECT_DOUBLE_EQ(c.lo, 2.0);
  EXPECT_DOUBLE_EQ(c.hi, 2.0);
  EXPECT_DOUBLE_EQ(c.effect_size, 0.0);
  // Differences ~ N(1, 1), 400 pairs: the interval is about mean -+ 1.96 / sqrt(400).
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> a, b;
  for (int i = 0; i < 400; ++i) {
    b.push_back(10.0 * noise(rng));
    a.push_back(b.back() + 1.0 + noise(rng));
  }
  const PairedDifference d = pairedBootstrap(a, b, 7);
  EXPECT_LT(d.lo, d.mean);
  EXPECT_GT(d.hi, d.mean);
  EXPECT_NEAR(d.hi - d.lo, 2 * 1.96 / 20.0, 0.25 * 2 * 1.96 / 20.0);
  EXPECT_NEAR(d.effect_size, 1.0, 0.15);
  // Seeded: the same interval again.
  const PairedDifference again = pairedBootstrap(a, b, 7);
  EXPECT_EQ(d.lo, again.lo);
  EXPECT_EQ(d.hi, again.hi);
}

}  // namespace
}  // namespace exsim
