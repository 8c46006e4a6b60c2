// Adaptive multilevel splitting over latent worlds (generalised for ties: Brehier, Gazeau,
// Goudenege, Lelievre and Rousset 2016). N particles start from the nominal distribution. At each
// level the K particles of highest objective are found and every particle at or above the K-th
// highest objective L is killed (ties die together); each killed particle restarts as a copy of
// a surviving one chosen at random and takes `steps` preconditioned Crank-Nicolson steps,
// z' = rho z + sqrt(1 - rho^2) xi, each one a trial, kept only when its objective is below L.
// The steps leave the nominal distribution restricted to {objective < L} invariant, so with
// K_j killed at level j and a fraction f of the final particles counterexamples,
//   p = prod_j (1 - K_j / N) f
// estimates the nominal probability of a counterexample without bias. The search stops when the
// level reaches failure (the K-th highest objective is negative), when every particle ties, or
// when the budget ends (the estimate is then not converged, and says so). The interval is
// log-normal with var log p = sum_j K_j / (N (N - K_j)) + (1 - f) / (N f), the variance of
// independent levels, which for K = 1 is the known -log(p) / N of idealised splitting.
#ifndef MEND_TOOLS_CAMPAIGN_FALSIFY_AMS_SEARCH_H_
#define MEND_TOOLS_CAMPAIGN_FALSIFY_AMS_SEARCH_H_

#include "tools/campaign/falsify/search.h"

namespace mend::campaign {

class AmsSearch : public Search {
 public:
  AmsSearch(const LatentSpace& space, const SearchOptions& options);

  std::vector<Latent> Propose(int left) override;
  std::vector<std::optional<double>> LastWeights() const override;
  void Observe(const std::vector<Observed>& trials) override;
  nlohmann::json Progress() const override;
  ProbabilityEstimate EstimateFor(const std::vector<bool>& in_set) const override;

 private:
  struct Particle {
    Latent z;
    double objective = 0;
    int trial = -1;  // the observed trial (in Observe order) whose world it holds
    int eve = 0;     // the initial particle it descends from
  };
  // Starts the next level; false when the search is done.
  bool NextLevel();

  const LatentSpace& space_;
  SearchOptions options_;
  std::vector<Particle> particles_;
  std::vector<int> moving_;     // the killed particles taking their steps
  int step_ = 0;                // of the current level's steps
  double level_ = 0;            // the current level L
  std::vector<int> killed_;     // K_j per level
  std::vector<double> levels_;  // L_j per level
  bool done_ = false;
  int observed_ = 0;              // trials observed so far
  std::vector<Latent> proposed_;  // the last Propose (one per moving particle, in order)
  int proposals_ = 0;             // Propose calls, for the random streams
  nlohmann::json progress_;
};

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_FALSIFY_AMS_SEARCH_H_
