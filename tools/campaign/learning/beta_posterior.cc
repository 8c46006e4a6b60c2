#include "tools/campaign/learning/beta_posterior.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mend::campaign {
namespace {

// The continued fraction of I_x(a, b) (A&S 26.5.8), by the modified Lentz method.
double BetaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEpsilon = 1e-16;
  double c = 1;
  double d = 1 - (a + b) * x / (a + 1);
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    // the even step
    double aa = m * (b - m) * x / ((a + m2 - 1) * (a + m2));
    d = 1 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1 / d;
    h *= d * c;
    // the odd step
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1));
    d = 1 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1) < kEpsilon) break;
  }
  return h;
}

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

double RegularizedIncompleteBeta(double a, double b, double x) {
  Require(a > 0 && b > 0, "RegularizedIncompleteBeta: a and b must be positive");
  Require(x >= 0 && x <= 1, "RegularizedIncompleteBeta: x must be in [0, 1]");
  if (x == 0) return 0;
  if (x == 1) return 1;
  // x^a (1-x)^b / B(a, b), in logarithms
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1) / (a + b + 2)) return front * BetaContinuedFraction(a, b, x) / a;
  return 1 - front * BetaContinuedFraction(b, a, 1 - x) / b;
}

double BetaQuantile(double a, double b, double p) {
  Require(a > 0 && b > 0, "BetaQuantile: a and b must be positive");
  Require(p >= 0 && p <= 1, "BetaQuantile: p must be in [0, 1]");
  double lo = 0, hi = 1;
  while (hi - lo > 1e-14) {
    const double mid = 0.5 * (lo + hi);
    if (RegularizedIncompleteBeta(a, b, mid) < p) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

Interval BetaPosterior::Credible(double level) const {
  Require(level > 0 && level < 1, "BetaPosterior::Credible: the level must be in (0, 1)");
  const double tail = 0.5 * (1 - level);
  return {BetaQuantile(alpha(), beta(), tail), BetaQuantile(alpha(), beta(), 1 - tail)};
}

BetaPosterior JeffreysPosterior(int true_count, int n) {
  Require(true_count >= 0 && n >= 0, "JeffreysPosterior: counts must not be negative");
  Require(true_count <= n, "JeffreysPosterior: " + std::to_string(true_count) +
                               " true readings exceed the " + std::to_string(n) + " readings");
  return {true_count, n};
}

}  // namespace mend::campaign
