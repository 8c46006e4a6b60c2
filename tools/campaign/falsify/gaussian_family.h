// The cross-entropy method's search distribution over latent scores (latent_world.h): a normal
// with a mean and a spread per key and, when asked, correlations between keys. Because each
// key's value is its nominal distribution's at the score, this family is, per key, the
// config's own family moved: a normal key stays a normal with its clip (another mean and
// sigma), a uniform stays on its interval, a mixture's weights shift (the score picks the
// component) and its components stay. N(0, I) is the nominal distribution itself.
#ifndef MEND_TOOLS_CAMPAIGN_FALSIFY_GAUSSIAN_FAMILY_H_
#define MEND_TOOLS_CAMPAIGN_FALSIFY_GAUSSIAN_FAMILY_H_

#include <random>
#include <vector>

#include "tools/campaign/falsify/latent_world.h"

namespace mend::campaign {

struct FitOptions {
  double smoothing = 0.7;   // weight of the new fit against the previous distribution
  bool correlated = false;  // fit a full covariance (else one spread per key)
  double shrinkage = 0.5;   // correlated: off-diagonal covariances scaled by (1 - shrinkage)
  double min_sigma = 0.25;  // no spread below this (a fit to few elites must not collapse)
  // Screening: a score is refitted only when the elites moved it, their weighted mean at least
  // screen_shift standard errors from the previous mean or their spread at most screen_spread
  // of the previous spread; the others keep their previous mean and spread (at first the
  // nominal's, so a key that does not matter leaves every weight exactly as it was, and the
  // weights of many keys cannot degenerate from the noise of a fit to few elites).
  double screen_shift = 3.0;
  double screen_spread = 0.4;
};

class GaussianFamily {
 public:
  // N(0, I) over `dims` scores: the nominal distribution.
  static GaussianFamily Nominal(int dims);

  // The weighted fit to `points`, smoothed toward `previous`, the scores screened (FitOptions).
  // `moved`, when given, gets the dimensions refitted.
  static GaussianFamily Fit(const std::vector<Latent>& points, const std::vector<double>& weights,
                            const GaussianFamily& previous, const FitOptions& options,
                            std::vector<int>* moved = nullptr);

  Latent Sample(std::mt19937_64& rng) const;
  double LogDensity(const Latent& z) const;

  int dims() const { return static_cast<int>(mean_.size()); }
  const std::vector<double>& mean() const { return mean_; }
  double Sigma(int dim) const;  // the spread of one score
  bool correlated() const { return correlated_; }

 private:
  GaussianFamily(std::vector<double> mean, std::vector<double> covariance, bool correlated);

  std::vector<double> mean_;
  std::vector<double> covariance_;  // dims x dims, row-major
  std::vector<double> cholesky_;    // lower triangular factor of covariance_
  double log_det_ = 0;
  bool correlated_ = false;
};

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_FALSIFY_GAUSSIAN_FAMILY_H_
