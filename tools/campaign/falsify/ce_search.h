// The cross-entropy method over latent worlds (and plain Monte Carlo, the same without its
// fits). Iteration 0 samples the nominal distribution; after each, the elites (the trials whose
// objective is at most the elite fraction's quantile, or every counterexample once that
// quantile is below 0) are fitted by GaussianFamily, smoothed, and the next iteration samples
// the fit. The estimate weighs every trial of every iteration by the balance heuristic of
// multiple importance sampling: w = nominal density / (sum over iterations t of n_t/N q_t), so
// a weight is at most N / n_0 and plain Monte Carlo's weights are all 1.
#ifndef MEND_TOOLS_CAMPAIGN_FALSIFY_CE_SEARCH_H_
#define MEND_TOOLS_CAMPAIGN_FALSIFY_CE_SEARCH_H_

#include "tools/campaign/falsify/search.h"

namespace mend::campaign {

class CeSearch : public Search {
 public:
  // `fit`: false for plain Monte Carlo (every iteration the nominal distribution).
  CeSearch(const LatentSpace& space, const SearchOptions& options, bool fit);

  std::vector<Latent> Propose(int left) override;
  std::vector<std::optional<double>> LastWeights() const override;
  void Observe(const std::vector<Observed>& trials) override;
  nlohmann::json Progress() const override;
  ProbabilityEstimate EstimateFor(const std::vector<bool>& in_set) const override;

 private:
  // The balance-heuristic weight of every observed trial.
  std::vector<double> Weights() const;

  const LatentSpace& space_;
  SearchOptions options_;
  bool fit_;
  std::vector<GaussianFamily> families_;  // q_t; the last one is the next iteration's
  std::vector<int> counts_;               // n_t of the iterations observed
  std::vector<Latent> proposed_;          // the last Propose
  std::vector<Observed> trials_;          // every observed trial, in order
  std::vector<int> iteration_of_;         // the iteration of each
  nlohmann::json progress_;
};

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_FALSIFY_CE_SEARCH_H_
