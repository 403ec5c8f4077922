#pragma once

#include <cstdint>
#include <vector>

namespace exsim {

// The statistics a reviewer asks of a paired comparison of strategies (issue 17 section 4):
// a confidence interval of the mean paired difference, an effect size, a multiple-testing
// correction, a binomial interval for an existence claim and the sample size a sign test
// needs. Pure functions of their inputs (the bootstrap is seeded), so reports are
// reproducible.

/// Mean of the paired differences a[i] - b[i] with a percentile-bootstrap confidence interval
/// (resampling the pairs, i.e. the starts), and Cohen's d_z effect size (mean difference over
/// the standard deviation of the differences; 0 when they do not vary).
struct PairedDifference {
  std::size_t n = 0;
  double mean = 0.0;
  double lo = 0.0, hi = 0.0;  // the interval's bounds
  double effect_size = 0.0;   // d_z
};
/// 'confidence' in (0, 1), 'resamples' >= 1; the same seed gives the same interval. Fewer
/// than 2 pairs: the interval is the mean itself.
PairedDifference pairedBootstrap(const std::vector<double>& a, const std::vector<double>& b,
                                 std::uint64_t seed, double confidence = 0.95,
                                 int resamples = 10000);

/// Holm's step-down adjustment of p-values for testing them together: each adjusted value is
/// compared with the same alpha, and the family-wise error rate stays at most alpha. Same
/// order as the input.
std::vector<double> holmAdjust(const std::vector<double>& p_values);

/// Wilson score interval of a binomial proportion k / n at 'confidence'.
struct Proportion {
  double estimate = 0.0;
  double lo = 0.0, hi = 0.0;
};
Proportion wilsonInterval(int k, int n, double confidence = 0.95);

/// Power of the one-sided exact sign test at level 'alpha' with n pairs when a pair holds
/// with probability 'p_holds' (> 1/2 for an effect in the tested direction).
double signTestPower(int n, double p_holds, double alpha = 0.05);
/// The smallest number of pairs (starts) for which signTestPower reaches 'power', or -1 if
/// none up to 'max_n' does (no effect, or too small to detect).
int startsForPower(double p_holds, double power = 0.8, double alpha = 0.05, int max_n = 2000);

/// The standard normal quantile (inverse CDF) of p in (0, 1).
double normalQuantile(double p);

}  // namespace exsim
