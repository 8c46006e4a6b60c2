// Wilson intervals, Newcombe's paired-difference interval and the exact McNemar test.
#include "tools/campaign/summary/statistics.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mend::campaign {
namespace {

// user-input checks: the message names the function, the argument and its value
void RequireConfidence(const char* function, double confidence) {
  if (!(confidence > 0 && confidence < 1)) {
    throw std::invalid_argument(std::string(function) + ": confidence must be in (0, 1), got " +
                                std::to_string(confidence));
  }
}

void RequireCount(const char* function, const char* name, int64_t value) {
  if (value < 0) {
    throw std::invalid_argument(std::string(function) + ": " + name + " must be >= 0, got " +
                                std::to_string(value));
  }
}

// the two-sided normal critical value z with P(|Z| <= z) = confidence
double TwoSidedZ(double confidence) {
  return NormalQuantile(1 - (1 - confidence) / 2);
}

// Wilson score interval for x successes of n > 0 trials (counts as doubles so that the
// marginal counts of a paired table may exceed an int)
Interval Wilson(double x, double n, double z) {
  double z2 = z * z;
  double center = (x + z2 / 2) / (n + z2);
  double half = z * std::sqrt(x * (n - x) / n + z2 / 4) / (n + z2);
  Interval ci{std::max(0.0, center - half), std::min(1.0, center + half)};
  if (x == 0) ci.lo = 0;
  if (x == n) ci.hi = 1;
  return ci;
}

//---------------------------------------------------------------------------------------------
// Binomial(m, 1/2) terms after Loader, "Fast and accurate computation of binomial
// probabilities" (2000): log pmf = stirlerr and deviance terms, no cancelling lgamma values.

// stirlerr(n) = log(n!) - log(sqrt(2 pi n) (n/e)^n), exactly for n <= 15 (computed to 50
// digits with Python's decimal module), by its asymptotic series above
double StirlingError(double n) {
  static constexpr std::array<double, 16> kSmall = {
      0.0,
      0.08106146679532726,
      0.0413406959554093,
      0.02767792568499834,
      0.020790672103765093,
      0.016644691189821193,
      0.013876128823070748,
      0.01189670994589177,
      0.010411265261972096,
      0.009255462182712733,
      0.00833056343336287,
      0.007573675487951841,
      0.00694284010720953,
      0.006408994188004207,
      0.0059513701127588475,
      0.005554733551962801,
  };
  if (n <= 15) return kSmall[static_cast<int>(n)];
  constexpr double kS0 = 1.0 / 12, kS1 = 1.0 / 360, kS2 = 1.0 / 1260, kS3 = 1.0 / 1680,
                   kS4 = 1.0 / 1188;
  double nn = n * n;
  if (n > 500) return (kS0 - kS1 / nn) / n;
  if (n > 80) return (kS0 - (kS1 - kS2 / nn) / nn) / n;
  if (n > 35) return (kS0 - (kS1 - (kS2 - kS3 / nn) / nn) / nn) / n;
  return (kS0 - (kS1 - (kS2 - (kS3 - kS4 / nn) / nn) / nn) / nn) / n;
}

// bd0(x, np) = x log(x / np) + np - x, by a series when x is near np
double DevianceTerm(double x, double np) {
  if (std::abs(x - np) < 0.1 * (x + np)) {
    double v = (x - np) / (x + np);
    double s = (x - np) * v;
    double ej = 2 * x * v;
    v *= v;
    for (int j = 1; j < 1000; ++j) {
      ej *= v;
      double next = s + ej / (2 * j + 1);
      if (next == s) return next;
      s = next;
    }
    return s;
  }
  return x * std::log(x / np) + np - x;
}

// log P(X = k) for X ~ Binomial(m, 1/2), 0 < k < m
double LogHalfBinomialPmf(double k, double m) {
  double half = m / 2;
  double lc = StirlingError(m) - StirlingError(k) - StirlingError(m - k) - DevianceTerm(k, half) -
              DevianceTerm(m - k, half);
  double lf = std::log(2 * std::numbers::pi) + std::log(k) + std::log1p(-k / m);
  return lc - 0.5 * lf;
}

}  // namespace

double NormalQuantile(double p) {
  if (!(p >= 0 && p <= 1)) {
    throw std::invalid_argument("NormalQuantile: p must be in [0, 1], got " + std::to_string(p));
  }
  if (p == 0) return -std::numeric_limits<double>::infinity();
  if (p == 1) return std::numeric_limits<double>::infinity();
  // the upper half by symmetry: 1 - p is exact for p >= 1/2, and the refinement below then
  // works on a small tail probability rather than on a difference of numbers near 1
  if (p > 0.5) return -NormalQuantile(1 - p);

  // Acklam's rational approximation (relative error below 1.15e-9)
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                 -2.759285104469687e+02, 1.383577518672690e+02,
                                 -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                 -1.556989798598866e+02, 6.680131188771972e+01,
                                 -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                 -2.400758277161838e+00, -2.549732539343734e+00,
                                 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                                 2.445134137142996e+00, 3.754408661907416e+00};
  constexpr double kLowRegion = 0.02425;
  double x;
  if (p < kLowRegion) {
    double q = std::sqrt(-2 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else {
    double q = p - 0.5;
    double r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }

  // one Halley step on Phi(x) - p = 0, with Phi from erfc (accurate in the lower tail)
  double e = 0.5 * std::erfc(-x / std::numbers::sqrt2) - p;
  double u = e * std::sqrt(2 * std::numbers::pi) * std::exp(x * x / 2);
  return x - u / (1 + x * u / 2);
}

double McNemarExactP(int a_only, int b_only) {
  RequireCount("McNemarExactP", "a_only", a_only);
  RequireCount("McNemarExactP", "b_only", b_only);
  // |a - b| <= 1 puts at least half the mass at or below the smaller count: p = 1 exactly
  if (std::abs(static_cast<int64_t>(a_only) - b_only) <= 1) return 1.0;
  int64_t k = std::min(a_only, b_only);
  int64_t m = static_cast<int64_t>(a_only) + b_only;
  // k == 0: 2 P(X = 0) = 2^(1 - m), exactly (0 once it underflows)
  if (k == 0) return std::ldexp(1.0, static_cast<int>(std::max<int64_t>(1 - m, -2000)));

  // P(X <= k) = P(X = k) * sum_{i <= k} t_i with t_k = 1, t_{i-1} = t_i * i / (m - i + 1);
  // k < m / 2, so the terms fall and the sum stops once they no longer change it
  double sum = 1, term = 1;
  for (int64_t i = k; i > 0; --i) {
    term *= static_cast<double>(i) / static_cast<double>(m - i + 1);
    double next = sum + term;
    if (next == sum) break;
    sum = next;
  }
  double log_p = std::numbers::ln2 +
                 LogHalfBinomialPmf(static_cast<double>(k), static_cast<double>(m)) + std::log(sum);
  return std::min(1.0, std::exp(log_p));
}

Interval WilsonInterval(int successes, int trials, double confidence) {
  RequireConfidence("WilsonInterval", confidence);
  RequireCount("WilsonInterval", "successes", successes);
  RequireCount("WilsonInterval", "trials", trials);
  if (successes > trials) {
    throw std::invalid_argument("WilsonInterval: successes (" + std::to_string(successes) +
                                ") exceed trials (" + std::to_string(trials) + ")");
  }
  if (trials == 0) return {0, 1};
  return Wilson(successes, trials, TwoSidedZ(confidence));
}

PairedComparison ComparePaired(int both, int a_only, int b_only, int neither, double confidence) {
  RequireConfidence("ComparePaired", confidence);
  RequireCount("ComparePaired", "both", both);
  RequireCount("ComparePaired", "a_only", a_only);
  RequireCount("ComparePaired", "b_only", b_only);
  RequireCount("ComparePaired", "neither", neither);
  PairedComparison result;
  result.both = both;
  result.a_only = a_only;
  result.b_only = b_only;
  result.neither = neither;
  result.mcnemar_p = McNemarExactP(a_only, b_only);

  // Newcombe's notation: A = both, B = a_only, C = b_only, D = neither
  double A = both, B = a_only, C = b_only, D = neither;
  double n = A + B + C + D;
  if (n == 0) {
    result.difference_ci = {-1, 1};
    return result;
  }
  result.difference = (B - C) / n;

  // the marginal success rates and their Wilson intervals
  double z = TwoSidedZ(confidence);
  double p1 = (A + B) / n, p2 = (A + C) / n;
  Interval ci1 = Wilson(A + B, n, z), ci2 = Wilson(A + C, n, z);
  double dl1 = p1 - ci1.lo, du1 = ci1.hi - p1;
  double dl2 = p2 - ci2.lo, du2 = ci2.hi - p2;

  // phi correlation of the table, its positive numerator reduced by n / 2 (at most to 0)
  double phi = 0;
  double denominator = std::sqrt((A + B) * (C + D) * (A + C) * (B + D));
  if (denominator > 0) {
    double numerator = A * D - B * C;
    if (numerator > 0) numerator = std::max(numerator - n / 2, 0.0);
    phi = numerator / denominator;
  }

  double lower_spread = std::sqrt(std::max(0.0, dl1 * dl1 - 2 * phi * dl1 * du2 + du2 * du2));
  double upper_spread = std::sqrt(std::max(0.0, du1 * du1 - 2 * phi * du1 * dl2 + dl2 * dl2));
  result.difference_ci = {std::max(-1.0, result.difference - lower_spread),
                          std::min(1.0, result.difference + upper_spread)};
  return result;
}

PairedComparison ComparePairedOutcomes(const std::vector<bool>& a, const std::vector<bool>& b,
                                       double confidence) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("ComparePairedOutcomes: a has " + std::to_string(a.size()) +
                                " outcomes but b has " + std::to_string(b.size()));
  }
  if (a.size() > static_cast<size_t>(INT_MAX)) {
    throw std::invalid_argument("ComparePairedOutcomes: more than INT_MAX trials");
  }
  int both = 0, a_only = 0, b_only = 0, neither = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i] && b[i]) {
      ++both;
    } else if (a[i]) {
      ++a_only;
    } else if (b[i]) {
      ++b_only;
    } else {
      ++neither;
    }
  }
  return ComparePaired(both, a_only, b_only, neither, confidence);
}

}  // namespace mend::campaign
