#include "experiment/paired_tests.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "experiment/statistics.h"
#include "experiment/text_format.h"

namespace exsim {

double binomialUpperTail(int n, int k) {
  if (n < 0) return 0.0;
  if (k <= 0) return 1.0;
  if (k > n) return 0.0;
  if (n <= 62) {
    // C(n, i) for i = 0..n fits in 64 bits up to n = 62, and so does their sum 2^n.
    std::uint64_t c = 1, sum = 0;
    for (int i = 0; i <= n; ++i) {
      if (i >= k) sum += c;
      c = c * static_cast<std::uint64_t>(n - i) / static_cast<std::uint64_t>(i + 1);
    }
    return static_cast<double>(static_cast<long double>(sum) / std::ldexp(1.0L, n));
  }
  long double sum = 0.0L;
  for (int i = k; i <= n; ++i) {
    const long double log_term = std::lgamma(n + 1.0L) - std::lgamma(i + 1.0L) -
                                 std::lgamma(n - i + 1.0L) - n * std::log(2.0L);
    sum += std::exp(log_term);
  }
  return static_cast<double>(std::min(1.0L, sum));
}

double signTestPValue(int holds, int fails, bool two_sided) {
  const int n = holds + fails;
  if (n <= 0) return 1.0;
  if (!two_sided) return binomialUpperTail(n, holds);
  return std::min(1.0, 2.0 * binomialUpperTail(n, std::max(holds, fails)));
}

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::Supported:
      return "supported";
    case Verdict::NotSupported:
      return "not supported";
    case Verdict::Mixed:
      return "mixed";
    case Verdict::NotTestable:
      return "not testable";
  }
  return "?";
}

Verdict negateVerdict(Verdict v) {
  if (v == Verdict::Supported) return Verdict::NotSupported;
  if (v == Verdict::NotSupported) return Verdict::Supported;
  return v;
}

namespace {

PairedTest describePairs(const std::vector<double>& a, const std::vector<double>& b,
                         std::uint64_t seed) {
  PairedTest t;
  t.pairs = std::min(a.size(), b.size());
  std::vector<double> d, rel;
  for (std::size_t i = 0; i < t.pairs; ++i) {
    d.push_back(a[i] - b[i]);
    if (b[i] != 0.0) rel.push_back((a[i] - b[i]) / std::abs(b[i]));
  }
  t.mean_a = sampleMean(std::vector<double>(a.begin(), a.begin() + static_cast<long>(t.pairs)));
  t.mean_b = sampleMean(std::vector<double>(b.begin(), b.begin() + static_cast<long>(t.pairs)));
  t.mean_diff = sampleMean(d);
  t.median_diff = sampleMedian(d);
  t.mean_rel_diff = sampleMean(rel);
  const PairedDifference boot =
      pairedBootstrap(std::vector<double>(a.begin(), a.begin() + static_cast<long>(t.pairs)),
                      std::vector<double>(b.begin(), b.begin() + static_cast<long>(t.pairs)), seed);
  t.diff_lo = boot.lo;
  t.diff_hi = boot.hi;
  t.effect_size = boot.effect_size;
  return t;
}

bool tied(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
}

}  // namespace

Verdict signVerdict(const PairedTest& t, double p, double alpha) {
  if (t.pairs == 0) return Verdict::NotTestable;
  if (t.holds <= t.fails) return Verdict::NotSupported;
  return p <= alpha ? Verdict::Supported : Verdict::Mixed;
}

PairedTest testGreater(const std::vector<double>& a, const std::vector<double>& b,
                       const VerdictRule& rule, std::uint64_t seed) {
  PairedTest t = describePairs(a, b, seed);
  for (std::size_t i = 0; i < t.pairs; ++i) {
    if (tied(a[i], b[i])) {
      ++t.ties;
    } else if (a[i] > b[i]) {
      ++t.holds;
    } else {
      ++t.fails;
    }
  }
  t.p_value = signTestPValue(static_cast<int>(t.holds), static_cast<int>(t.fails), false);
  t.p_holm = t.p_value;
  t.verdict = signVerdict(t, t.p_value, rule.alpha);
  return t;
}

PairedTest testSimilar(const std::vector<double>& a, const std::vector<double>& b,
                       const VerdictRule& rule, std::uint64_t seed) {
  PairedTest t = describePairs(a, b, seed);
  for (std::size_t i = 0; i < t.pairs; ++i) {
    const double tol = rule.similar_tolerance * 0.5 * (std::abs(a[i]) + std::abs(b[i]));
    if (tied(a[i], b[i])) ++t.ties;
    if (tied(a[i], b[i]) || std::abs(a[i] - b[i]) <= tol) {
      ++t.holds;
    } else {
      ++t.fails;
    }
  }
  // The same rule as testGreater, on "within tolerance" instead of "greater".
  t.p_value = signTestPValue(static_cast<int>(t.holds), static_cast<int>(t.fails), false);
  t.p_holm = t.p_value;
  t.verdict = signVerdict(t, t.p_value, rule.alpha);
  return t;
}

double kendallTau(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return 0.0;
  long long score = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double dx = x[i] - x[j], dy = y[i] - y[j];
      if (dx == 0.0 || dy == 0.0) continue;
      score += (dx > 0) == (dy > 0) ? 1 : -1;
    }
  }
  return static_cast<double>(score) / (0.5 * static_cast<double>(n) * static_cast<double>(n - 1));
}

}  // namespace exsim
