// A falsifier's search over latent worlds (latent_world.h): it proposes the worlds of each
// iteration, is told how they scored (trial_score.h), and estimates the nominal probability of a
// counterexample from everything it saw. Its proposals depend only on its seed and the scores it
// was told, so a run, any --jobs and a resume (which tells it the recorded scores again) propose
// the same worlds.
#ifndef MEND_TOOLS_CAMPAIGN_FALSIFY_SEARCH_H_
#define MEND_TOOLS_CAMPAIGN_FALSIFY_SEARCH_H_

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "tools/campaign/falsify/gaussian_family.h"
#include "tools/campaign/falsify/latent_world.h"

namespace mend::campaign {

struct SearchOptions {
  std::string method = "ce";  // mc, ce or ams
  int budget = 600;           // trials in all
  uint64_t seed = 1;
  // ce: samples per iteration, the elite fraction, the fit (smoothing, correlations)
  int ce_samples = 100;
  double elite = 0.1;
  FitOptions fit;
  // ams: particles, the fraction killed per level, MCMC steps per killed particle, and the
  // preconditioned Crank-Nicolson correlation of a step (z' = rho z + sqrt(1 - rho^2) xi)
  int particles = 30;
  double kill = 0.5;
  int steps = 3;
  double rho = 0.7;
};

// The names of the methods, for --method.
const std::vector<std::string>& SearchMethods();

// A trial as the search is told it.
struct Observed {
  Latent z;
  double objective = 0;  // trial_score.h: negative for a counterexample
};

// An estimate of a probability under the nominal distribution, with a 95% interval.
struct ProbabilityEstimate {
  double p = 0, lo = 0, hi = 0;
  // ce: the effective sample size of the weighted counterexamples, (sum w)^2 / sum w^2; else
  // unset.
  std::optional<double> ess;
  bool trusted = true;  // false: the search says why in `warning`
  std::string warning;
  std::string how;  // in words: the estimator
};

class Search {
 public:
  virtual ~Search() = default;
  // The worlds of the next iteration, at most `left` (> 0) of them; empty: the search is done.
  virtual std::vector<Latent> Propose(int left) = 0;
  // Per world of the last Propose: its importance weight, the nominal density over the density
  // it was proposed from (1 for plain Monte Carlo; unset for ams, which does not weight).
  virtual std::vector<std::optional<double>> LastWeights() const = 0;
  // The scores of the last Propose's worlds, in order (fewer when the budget ran out).
  virtual void Observe(const std::vector<Observed>& trials) = 0;
  // The iteration just observed (iterations.jsonl): its level, counts and search distribution.
  virtual nlohmann::json Progress() const = 0;
  // The nominal probability of the observed trials marked in `in_set` (in Observe order), which
  // must be counterexamples: every counterexample for the failure probability, a mode's for the
  // mode's.
  virtual ProbabilityEstimate EstimateFor(const std::vector<bool>& in_set) const = 0;
};

// The search `options.method` names over `space`. Throws std::invalid_argument for another name.
std::unique_ptr<Search> MakeSearch(const LatentSpace& space, const SearchOptions& options);

// A random stream of the search, by its seed and a purpose number (portable).
std::mt19937_64 SearchStream(uint64_t seed, uint64_t purpose);

// A Wilson 95% interval for k successes of n.
ProbabilityEstimate WilsonEstimate(int k, int n);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_FALSIFY_SEARCH_H_
