// Adaptive multilevel splitting over latent worlds (generalised for ties: Brehier, Gazeau,
// Goudenege, Lelievre and Rousset 2016). N particles (30) start from the nominal distribution. At
// each level the K particles of highest objective are found and every particle at or above the K-th
// highest objective L is killed (ties die together); each killed particle restarts as a copy of
// a surviving one chosen at random and takes `steps` preconditioned Crank-Nicolson steps,
// z' = rho z + sqrt(1 - rho^2) xi, each one a trial, kept only when its objective is below L.
// The steps leave the nominal distribution restricted to {objective < L} invariant, so with
// K_j killed at level j and a fraction f of the final particles counterexamples,
//   p = prod_j (1 - K_j / N) f
// estimates the nominal probability of a counterexample without bias. The search stops when the
// level reaches failure (the K-th highest objective is negative), when every particle ties, or
// when the budget ends (a run that did not reach failure is left out of the estimate, and when
// no run did, its estimate is given but flagged as biased). A run that reached failure with
// budget to spare is followed by another, independent one; the estimate is their mean. The interval
// is log-normal with var log p = sum_j K_j / (N (N - K_j)) + (1 - f) / (N f), the variance of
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
  // One splitting run. When a run reaches failure with budget to spare, another independent
  // run starts (new particles, new streams), and the estimate averages the runs that reached
  // failure: at equal budgets a frequent failure does not leave most of the budget unspent.
  struct Run {
    std::vector<Particle> particles;
    std::vector<int> moving;  // the killed particles taking their steps
    int step = 0;             // of the current level's steps
    double level = 0;         // the current level L
    std::vector<int> killed;  // K_j per level
    bool done = false;        // no level below (failure reached, or every particle tied)
    bool converged() const;   // done, or the K-th highest objective is below 0
  };
  // Starts `run`'s next level; false when the run is done.
  bool NextLevel(Run* run);
  // The estimate of one run for `in_set`, as p with the variance of log p (-1: not converged).
  ProbabilityEstimate RunEstimate(const Run& run, const std::vector<bool>& in_set,
                                  double* variance_log) const;
  int KillCount(int n) const;

  const LatentSpace& space_;
  SearchOptions options_;
  std::vector<Run> runs_;
  int observed_ = 0;              // trials observed so far
  std::vector<Latent> proposed_;  // the last Propose (one per moving particle, in order)
  int proposals_ = 0;             // Propose calls, for the random streams
  nlohmann::json progress_;
};

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_FALSIFY_AMS_SEARCH_H_
