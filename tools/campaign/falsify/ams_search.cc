#include "tools/campaign/falsify/ams_search.h"

#include <algorithm>
#include <cmath>

#include "tools/campaign/falsify/normal_math.h"

namespace mend::campaign {

AmsSearch::AmsSearch(const LatentSpace& space, const SearchOptions& options)
    : space_(space), options_(options) {}

std::vector<Latent> AmsSearch::Propose(int left) {
  proposed_.clear();
  if (done_ || left <= 0) return proposed_;
  std::mt19937_64 rng = SearchStream(options_.seed, static_cast<uint64_t>(proposals_++));
  if (particles_.empty()) {  // the first iteration: N nominal particles
    const int n = std::min(left, options_.particles);
    for (int i = 0; i < n; ++i) {
      Latent z(space_.dims());
      for (double& v : z) v = StandardNormal(rng);
      proposed_.push_back(std::move(z));
    }
    return proposed_;
  }
  if (moving_.empty() && !NextLevel()) return proposed_;
  const double rho = options_.rho;
  const double spread = std::sqrt(1 - rho * rho);
  for (int i : moving_) {
    if (static_cast<int>(proposed_.size()) == left) break;
    Latent z = particles_[i].z;
    for (double& v : z) v = rho * v + spread * StandardNormal(rng);
    proposed_.push_back(std::move(z));
  }
  return proposed_;
}

bool AmsSearch::NextLevel() {
  const int n = static_cast<int>(particles_.size());
  std::vector<double> objectives;
  for (const Particle& p : particles_) objectives.push_back(p.objective);
  std::sort(objectives.begin(), objectives.end(), std::greater<>());
  const int k = std::clamp(static_cast<int>(std::lround(options_.kill * n)), 1, n);
  const double level = objectives[k - 1];
  if (level < 0) {  // the K-th highest is a counterexample: the level has reached failure
    done_ = true;
    return false;
  }
  std::vector<int> survivors;
  moving_.clear();
  for (int i = 0; i < n; ++i) {
    (particles_[i].objective >= level ? moving_ : survivors).push_back(i);
  }
  if (survivors.empty()) {  // every particle ties: no level below
    done_ = true;
    killed_.push_back(n);
    levels_.push_back(level);
    return false;
  }
  std::mt19937_64 rng =
      SearchStream(options_.seed, 0x616d730000000000ull + static_cast<uint64_t>(levels_.size()));
  for (int i : moving_) {
    particles_[i] = particles_[survivors[rng() % survivors.size()]];
  }
  killed_.push_back(static_cast<int>(moving_.size()));
  levels_.push_back(level);
  level_ = level;
  step_ = 0;
  return true;
}

std::vector<std::optional<double>> AmsSearch::LastWeights() const {
  return std::vector<std::optional<double>>(proposed_.size());
}

void AmsSearch::Observe(const std::vector<Observed>& trials) {
  int accepted = 0;
  const bool first = particles_.empty();
  if (first) {
    for (const Observed& t : trials) {
      const int eve = static_cast<int>(particles_.size());
      particles_.push_back({t.z, t.objective, observed_++, eve});
    }
  } else {
    for (size_t i = 0; i < trials.size(); ++i) {
      Particle& p = particles_[moving_[i]];
      const int trial = observed_++;
      if (trials[i].objective < level_) {
        p = {trials[i].z, trials[i].objective, trial, p.eve};
        ++accepted;
      }
    }
    if (trials.size() < moving_.size()) done_ = true;  // the budget ended within the level
    if (++step_ >= options_.steps) moving_.clear();
  }
  int counterexamples = 0;
  double lowest = 1e300;
  for (const Particle& p : particles_) {
    counterexamples += p.objective < 0;
    lowest = std::min(lowest, p.objective);
  }
  progress_ = {{"level_index", static_cast<int>(levels_.size())},
               {"level", first ? nlohmann::json(nullptr) : nlohmann::json(level_)},
               {"trials", trials.size()},
               {"accepted", first ? nlohmann::json(nullptr) : nlohmann::json(accepted)},
               {"particles_counterexamples", counterexamples},
               {"lowest", lowest}};
}

nlohmann::json AmsSearch::Progress() const {
  return progress_;
}

ProbabilityEstimate AmsSearch::EstimateFor(const std::vector<bool>& in_set) const {
  ProbabilityEstimate e;
  e.how =
      "adaptive multilevel splitting: the product of the levels' surviving fractions times the "
      "final particles' fraction in the set, a log-normal 95% interval";
  const int n = static_cast<int>(particles_.size());
  if (n == 0) return e;
  double log_factor = 0, variance = 0;
  for (int k : killed_) {
    if (k >= n) {
      e.warning = "every particle tied at a level: no counterexample was reached";
      e.trusted = false;
      return e;
    }
    log_factor += std::log(1 - double(k) / n);
    variance += double(k) / (double(n) * (n - k));
  }
  int in = 0;
  std::vector<int> by_eve(n, 0);
  for (const Particle& p : particles_) {
    const bool member = p.trial >= 0 && in_set.at(p.trial);
    in += member;
    by_eve[p.eve] += member;
  }
  const double f = double(in) / n;
  const double product = std::exp(log_factor);
  e.p = product * f;
  if (in == 0) {
    e.hi = product * 3.0 / n;  // the rule of three at the last level
    e.trusted = false;
    e.warning = "no final particle is in the set";
  } else {
    variance += (1 - f) / (n * f);
    double squares = 0;
    for (int c : by_eve) squares += double(c) * c;
    const double c = std::pow(double(n) / (n - 1), static_cast<double>(killed_.size()) + 1);
    const double genealogy =
        (c * product * product / (double(n) * n) * squares - (c - 1) * e.p * e.p) / (e.p * e.p);
    variance = std::max(variance, genealogy);
    const double half = 1.959963984540054 * std::sqrt(variance);
    e.lo = e.p * std::exp(-half);
    e.hi = std::min(1.0, e.p * std::exp(half));
  }
  std::vector<double> objectives;
  for (const Particle& p : particles_) objectives.push_back(p.objective);
  std::sort(objectives.begin(), objectives.end(), std::greater<>());
  const int k = std::clamp(static_cast<int>(std::lround(options_.kill * n)), 1, n);
  if (!done_ && objectives[k - 1] >= 0) {
    e.trusted = false;
    e.warning = "the levels did not reach failure within the budget: the estimate is biased";
  }
  return e;
}

}  // namespace mend::campaign
