#include "tools/campaign/falsify/gaussian_family.h"

#include <cmath>
#include <stdexcept>

#include "tools/campaign/falsify/normal_math.h"

namespace mend::campaign {

GaussianFamily::GaussianFamily(std::vector<double> mean, std::vector<double> covariance,
                               bool correlated)
    : mean_(std::move(mean)), covariance_(std::move(covariance)), correlated_(correlated) {
  const int n = dims();
  cholesky_.assign(static_cast<size_t>(n) * n, 0);
  log_det_ = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j <= i; ++j) {
      double sum = covariance_[i * n + j];
      for (int k = 0; k < j; ++k) sum -= cholesky_[i * n + k] * cholesky_[j * n + k];
      if (i == j) {
        if (!(sum > 0)) throw std::logic_error("the search covariance is not positive definite");
        cholesky_[i * n + i] = std::sqrt(sum);
        log_det_ += 2 * std::log(cholesky_[i * n + i]);
      } else {
        cholesky_[i * n + j] = sum / cholesky_[j * n + j];
      }
    }
  }
}

GaussianFamily GaussianFamily::Nominal(int dims) {
  std::vector<double> covariance(static_cast<size_t>(dims) * dims, 0);
  for (int i = 0; i < dims; ++i) covariance[i * dims + i] = 1;
  return GaussianFamily(std::vector<double>(dims, 0), std::move(covariance), false);
}

GaussianFamily GaussianFamily::Fit(const std::vector<Latent>& points,
                                   const std::vector<double>& weights,
                                   const GaussianFamily& previous, const FitOptions& options,
                                   std::vector<int>* moved) {
  const int n = previous.dims();
  double total = 0, total2 = 0;
  for (double w : weights) total += w, total2 += w * w;
  if (points.empty() || !(total > 0)) return previous;
  const double effective = total * total / total2;
  std::vector<double> mean(n, 0);
  for (size_t p = 0; p < points.size(); ++p) {
    for (int i = 0; i < n; ++i) mean[i] += weights[p] / total * points[p][i];
  }
  std::vector<double> covariance(static_cast<size_t>(n) * n, 0);
  for (size_t p = 0; p < points.size(); ++p) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j <= i; ++j) {
        covariance[i * n + j] +=
            weights[p] / total * (points[p][i] - mean[i]) * (points[p][j] - mean[j]);
      }
    }
  }
  std::vector<bool> refit(n);
  for (int i = 0; i < n; ++i) {
    const double sigma = previous.Sigma(i);
    const double shift = std::abs(mean[i] - previous.mean_[i]) / (sigma / std::sqrt(effective));
    refit[i] = shift >= options.screen_shift ||
               std::sqrt(covariance[i * n + i]) <= options.screen_spread * sigma;
    if (refit[i] && moved) moved->push_back(i);
  }
  const double a = options.smoothing;
  const double floor = options.min_sigma * options.min_sigma;
  for (int i = 0; i < n; ++i) {
    mean[i] = refit[i] ? a * mean[i] + (1 - a) * previous.mean_[i] : previous.mean_[i];
    for (int j = 0; j <= i; ++j) {
      double c = previous.covariance_[i * n + j];
      if (refit[i] && refit[j]) {
        c = a * covariance[i * n + j] + (1 - a) * c;
        if (i != j) c = options.correlated ? (1 - options.shrinkage) * c : 0;
      }
      if (i == j) c = std::max(c, std::min(floor, previous.covariance_[i * n + i]));
      covariance[i * n + j] = covariance[j * n + i] = c;
    }
  }
  if (options.correlated) {
    // keep it positive definite: shrink the correlations until the factor exists
    for (int attempt = 0; attempt < 30; ++attempt) {
      try {
        return GaussianFamily(mean, covariance, true);
      } catch (const std::logic_error&) {
        for (int i = 0; i < n; ++i) {
          for (int j = 0; j < n; ++j) {
            if (i != j) covariance[i * n + j] *= 0.5;
          }
        }
      }
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (i != j) covariance[i * n + j] = 0;
      }
    }
  }
  return GaussianFamily(std::move(mean), std::move(covariance), options.correlated);
}

Latent GaussianFamily::Sample(std::mt19937_64& rng) const {
  const int n = dims();
  std::vector<double> e(n);
  for (int i = 0; i < n; ++i) e[i] = StandardNormal(rng);
  Latent z(mean_);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k <= i; ++k) z[i] += cholesky_[i * n + k] * e[k];
  }
  return z;
}

double GaussianFamily::LogDensity(const Latent& z) const {
  const int n = dims();
  // solve L y = z - mean; the density's exponent is -|y|^2 / 2
  std::vector<double> y(n);
  double quadratic = 0;
  for (int i = 0; i < n; ++i) {
    double s = z[i] - mean_[i];
    for (int k = 0; k < i; ++k) s -= cholesky_[i * n + k] * y[k];
    y[i] = s / cholesky_[i * n + i];
    quadratic += y[i] * y[i];
  }
  return -0.5 * quadratic - 0.5 * log_det_ - 0.5 * n * std::log(2 * M_PI);
}

double GaussianFamily::Sigma(int dim) const {
  return std::sqrt(covariance_[dim * dims() + dim]);
}

}  // namespace mend::campaign
