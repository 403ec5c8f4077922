#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace exsim {

// The paired comparisons behind the findings (SPEC 9): exact sign tests on pairs of runs
// from the same start, with the verdict rule the report states.

/// P(X >= k) for X ~ Binomial(n, 1/2), summed exactly from the binomial coefficients
/// (integers up to n = 62, log-space terms beyond).
double binomialUpperTail(int n, int k);
/// Exact sign-test p-value for 'holds' pairs where a relation holds against 'fails' where the
/// opposite holds (ties already dropped): one-sided P(X >= holds), or two-sided
/// min(1, 2 P(X >= max(holds, fails))). 1 when there is no pair.
double signTestPValue(int holds, int fails, bool two_sided);

/// The verdict on one claim, from the data.
enum class Verdict { Supported, NotSupported, Mixed, NotTestable };
/// "supported", "not supported", "mixed", "not testable".
const char* verdictName(Verdict verdict);
/// Supported <-> not supported (for claims stated as negations).
Verdict negateVerdict(Verdict verdict);

/// Thresholds of the verdicts.
struct VerdictRule {
  /// Significance level of the sign tests, family-wise after Holm's correction.
  /// [Limit: (0, 1)]
  double alpha = 0.05;
  /// Two values are "similar" when they differ by at most this fraction of their mean.
  /// [Limit: >= 0]
  double similar_tolerance = 0.10;
  /// An existence claim (ClaimTest::Discordance) is supported when the 95 % interval of the
  /// share of counterexamples lies above this share, not supported when it lies below.
  /// [Limit: [0, 1)]
  double existence_share = 0.05;
  /// Power the report's "starts needed" aims at. [Limit: (0, 1)]
  double power = 0.8;
};

/// A paired comparison of a[i] with b[i] (same map, same start, different strategies).
struct PairedTest {
  /// Pairs compared; pairs where the relation holds, where the opposite holds, and ties.
  std::size_t pairs = 0, holds = 0, fails = 0, ties = 0;
  /// Means of a and b, mean and median of a - b, mean of (a - b) / b.
  double mean_a = 0, mean_b = 0, mean_diff = 0, median_diff = 0, mean_rel_diff = 0;
  /// 95 % percentile-bootstrap interval of the mean difference (over starts, seeded) and
  /// Cohen's d_z (mean difference over the standard deviation of the differences).
  double diff_lo = 0, diff_hi = 0, effect_size = 0;
  /// Exact one-sided sign-test p-value of holds against fails.
  double p_value = 1.0;
  /// p_value after Holm's correction over the tests of one analysis (analyzeFindings); the
  /// raw p_value until then.
  double p_holm = 1.0;
  /// Starts the sign test needs for VerdictRule::power at the observed share of holding
  /// pairs, at the strictest level of Holm's correction; -1 when the data show no effect in
  /// the claimed direction or it needs more than 2000.
  int starts_needed = -1;
  Verdict verdict = Verdict::NotTestable;
};

/// Tests "a > b" pair by pair: supported when it holds in more pairs than the opposite and
/// the one-sided exact sign test gives p <= alpha; not supported when it holds in at most as
/// many pairs as the opposite; mixed otherwise. Pairs equal within 1e-9 (relative) are ties.
/// 'seed' seeds the bootstrap interval.
PairedTest testGreater(const std::vector<double>& a, const std::vector<double>& b,
                       const VerdictRule& rule = {}, std::uint64_t seed = 1);
/// Tests "a is similar to b": a pair holds when |a - b| <= tolerance * (|a| + |b|) / 2, and
/// fails otherwise. Supported when more pairs hold than fail and the one-sided exact sign test
/// gives p <= alpha; not supported when at most half the pairs hold; mixed otherwise. Ties
/// count the pairs equal within 1e-9 (relative); they also hold.
PairedTest testSimilar(const std::vector<double>& a, const std::vector<double>& b,
                       const VerdictRule& rule = {}, std::uint64_t seed = 1);
/// The verdict rule of testGreater/testSimilar at p-value 'p' (e.g. after a correction).
Verdict signVerdict(const PairedTest& test, double p, double alpha);

/// Kendall's tau-a of (x, y): (concordant - discordant) pairs over all pairs; pairs tied in x
/// or y count as neither. 0 for fewer than two points.
double kendallTau(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace exsim
