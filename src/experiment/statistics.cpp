#include "experiment/statistics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>

namespace exsim {

namespace {

// ln C(n, k).
double logChoose(int n, int k) {
  return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
}

// P(X >= k) for X ~ Binomial(n, p).
double binomialTail(int n, int k, double p) {
  if (k <= 0) return 1.0;
  if (k > n) return 0.0;
  if (p <= 0.0) return 0.0;
  if (p >= 1.0) return 1.0;
  double sum = 0.0;
  for (int i = k; i <= n; ++i)
    sum += std::exp(logChoose(n, i) + i * std::log(p) + (n - i) * std::log1p(-p));
  return std::min(1.0, sum);
}

}  // namespace

double normalQuantile(double p) {
  // Acklam's rational approximation (relative error < 1.2e-9), refined by one Halley step.
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  p = std::clamp(p, 1e-300, 1.0 - 1e-16);
  double x;
  if (p < 0.02425) {
    const double q = std::sqrt(-2.0 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (p <= 1.0 - 0.02425) {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log1p(-p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(x * x / 2.0);
  return x - u / (1.0 + x * u / 2.0);
}

PairedDifference pairedBootstrap(const std::vector<double>& a, const std::vector<double>& b,
                                 std::uint64_t seed, double confidence, int resamples) {
  PairedDifference out;
  const std::size_t n = std::min(a.size(), b.size());
  out.n = n;
  if (n == 0) return out;
  std::vector<double> diff(n);
  for (std::size_t i = 0; i < n; ++i) diff[i] = a[i] - b[i];
  out.mean = std::accumulate(diff.begin(), diff.end(), 0.0) / static_cast<double>(n);
  out.lo = out.hi = out.mean;
  if (n < 2) return out;
  double ss = 0.0;
  for (const double d : diff) ss += (d - out.mean) * (d - out.mean);
  const double sd = std::sqrt(ss / static_cast<double>(n - 1));
  out.effect_size = sd > 0.0 ? out.mean / sd : 0.0;
  // Percentile bootstrap over the pairs; the index draw is by rejection so that it is the
  // same on every standard library (std::uniform_int_distribution is not specified).
  std::mt19937_64 rng(seed);
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  auto draw = [&] {
    std::uint64_t v;
    do v = rng();
    while (v >= limit);
    return static_cast<std::size_t>(v % n);
  };
  std::vector<double> means(static_cast<std::size_t>(std::max(1, resamples)));
  for (double& m : means) {
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) s += diff[draw()];
    m = s / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  const double tail = (1.0 - confidence) / 2.0;
  auto at = [&](double q) {
    const double pos = q * static_cast<double>(means.size() - 1);
    const auto i = static_cast<std::size_t>(std::floor(pos));
    const std::size_t j = std::min(i + 1, means.size() - 1);
    return means[i] + (pos - static_cast<double>(i)) * (means[j] - means[i]);
  };
  out.lo = at(tail);
  out.hi = at(1.0 - tail);
  return out;
}

std::vector<double> holmAdjust(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return p[i] < p[j]; });
  std::vector<double> adjusted(m);
  double running = 0.0;  // adjusted values never fall along the sorted order
  for (std::size_t r = 0; r < m; ++r) {
    const double v = std::min(1.0, static_cast<double>(m - r) * p[order[r]]);
    running = std::max(running, v);
    adjusted[order[r]] = running;
  }
  return adjusted;
}

Proportion wilsonInterval(int k, int n, double confidence) {
  Proportion out;
  if (n <= 0) return out;
  const double z = normalQuantile(1.0 - (1.0 - confidence) / 2.0);
  const double ph = static_cast<double>(k) / n, z2 = z * z;
  const double centre = (ph + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z * std::sqrt(ph * (1.0 - ph) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  out.estimate = ph;
  out.lo = std::max(0.0, centre - half);
  out.hi = std::min(1.0, centre + half);
  return out;
}

double signTestPower(int n, double p_holds, double alpha) {
  if (n <= 0) return 0.0;
  // The smallest k whose one-sided exact p-value under p = 1/2 is at most alpha.
  int k = n + 1;
  for (int j = 0; j <= n; ++j) {
    if (binomialTail(n, j, 0.5) <= alpha) {
      k = j;
      break;
    }
  }
  return binomialTail(n, k, p_holds);
}

int startsForPower(double p_holds, double power, double alpha, int max_n) {
  if (p_holds <= 0.5) return -1;
  for (int n = 1; n <= max_n; ++n)
    if (signTestPower(n, p_holds, alpha) >= power) return n;
  return -1;
}

}  // namespace exsim
