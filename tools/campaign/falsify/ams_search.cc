#include "tools/campaign/falsify/ams_search.h"

#include <algorithm>
#include <cmath>

#include "tools/campaign/falsify/normal_math.h"

namespace mend::campaign {

AmsSearch::AmsSearch(const LatentSpace& space, const SearchOptions& options)
    : space_(space), options_(options) {}

int AmsSearch::KillCount(int n) const {
  return std::clamp(static_cast<int>(std::lround(options_.kill * n)), 1, n);
}

bool AmsSearch::Run::converged() const {
  return done;
}

std::vector<Latent> AmsSearch::Propose(int left) {
  proposed_.clear();
  if (left <= 0) return proposed_;
  std::mt19937_64 rng = SearchStream(options_.seed, static_cast<uint64_t>(proposals_++));
  if (runs_.empty() || (runs_.back().done && left >= options_.particles)) {
    runs_.emplace_back();  // a run's first iteration: N nominal particles
    const int n = std::min(left, options_.particles);
    for (int i = 0; i < n; ++i) {
      Latent z(space_.dims());
      for (double& v : z) v = StandardNormal(rng);
      proposed_.push_back(std::move(z));
    }
    return proposed_;
  }
  Run& run = runs_.back();
  if (run.done || (run.moving.empty() && !NextLevel(&run))) return proposed_;
  const double rho = options_.rho;
  const double spread = std::sqrt(1 - rho * rho);
  for (int i : run.moving) {
    if (static_cast<int>(proposed_.size()) == left) break;
    Latent z = run.particles[i].z;
    for (double& v : z) v = rho * v + spread * StandardNormal(rng);
    proposed_.push_back(std::move(z));
  }
  return proposed_;
}

bool AmsSearch::NextLevel(Run* run) {
  const int n = static_cast<int>(run->particles.size());
  std::vector<double> objectives;
  for (const Particle& p : run->particles) objectives.push_back(p.objective);
  std::sort(objectives.begin(), objectives.end(), std::greater<>());
  const double level = objectives[KillCount(n) - 1];
  if (level < 0) {  // the K-th highest is a counterexample: the level has reached failure
    run->done = true;
    return false;
  }
  std::vector<int> survivors;
  run->moving.clear();
  for (int i = 0; i < n; ++i) {
    (run->particles[i].objective >= level ? run->moving : survivors).push_back(i);
  }
  run->killed.push_back(static_cast<int>(run->moving.size()));
  if (survivors.empty()) {  // every particle ties: no level below
    run->done = true;
    run->moving.clear();
    return false;
  }
  const uint64_t stream = 0x616d730000000000ull + (static_cast<uint64_t>(runs_.size()) << 20) +
                          static_cast<uint64_t>(run->killed.size());
  std::mt19937_64 rng = SearchStream(options_.seed, stream);
  for (int i : run->moving) {
    run->particles[i] = run->particles[survivors[rng() % survivors.size()]];
  }
  run->level = level;
  run->step = 0;
  return true;
}

std::vector<std::optional<double>> AmsSearch::LastWeights() const {
  return std::vector<std::optional<double>>(proposed_.size());
}

void AmsSearch::Observe(const std::vector<Observed>& trials) {
  Run& run = runs_.back();
  int accepted = 0;
  const bool first = run.particles.empty();
  if (first) {
    for (const Observed& t : trials) {
      const int eve = static_cast<int>(run.particles.size());
      run.particles.push_back({t.z, t.objective, observed_++, eve});
    }
  } else {
    for (size_t i = 0; i < trials.size(); ++i) {
      Particle& p = run.particles[run.moving[i]];
      const int trial = observed_++;
      if (trials[i].objective < run.level) {
        p = {trials[i].z, trials[i].objective, trial, p.eve};
        ++accepted;
      }
    }
    if (++run.step >= options_.steps) run.moving.clear();
  }
  // a run whose K-th highest objective is now below 0 has reached failure
  if (run.moving.empty() && !run.done) {
    std::vector<double> objectives;
    for (const Particle& p : run.particles) objectives.push_back(p.objective);
    std::sort(objectives.begin(), objectives.end(), std::greater<>());
    const int n = static_cast<int>(objectives.size());
    if (n > 0 && objectives[KillCount(n) - 1] < 0) run.done = true;
  }
  int counterexamples = 0;
  double lowest = 1e300;
  for (const Particle& p : run.particles) {
    counterexamples += p.objective < 0;
    lowest = std::min(lowest, p.objective);
  }
  progress_ = {{"run", static_cast<int>(runs_.size()) - 1},
               {"level_index", static_cast<int>(run.killed.size())},
               {"level", first ? nlohmann::json(nullptr) : nlohmann::json(run.level)},
               {"trials", trials.size()},
               {"accepted", first ? nlohmann::json(nullptr) : nlohmann::json(accepted)},
               {"particles_counterexamples", counterexamples},
               {"lowest", lowest}};
}

nlohmann::json AmsSearch::Progress() const {
  return progress_;
}

ProbabilityEstimate AmsSearch::RunEstimate(const Run& run, const std::vector<bool>& in_set,
                                           double* variance_log) const {
  ProbabilityEstimate e;
  *variance_log = 0;
  const int n = static_cast<int>(run.particles.size());
  double log_factor = 0;
  for (int k : run.killed) {
    if (k >= n) {  // every particle tied: no counterexample reached
      e.trusted = false;
      e.warning = "every particle tied at a level: no counterexample was reached";
      return e;
    }
    log_factor += std::log(1 - double(k) / n);
    *variance_log += double(k) / (double(n) * (n - k));
  }
  int in = 0;
  std::vector<int> by_eve(n, 0);
  for (const Particle& p : run.particles) {
    const bool member = p.trial >= 0 && in_set.at(p.trial);
    in += member;
    by_eve[p.eve] += member;
  }
  const double f = double(in) / n;
  const double product = std::exp(log_factor);
  e.p = product * f;
  if (in == 0) {
    e.hi = product * 3.0 / n;  // the rule of three at the last level
    *variance_log = -1;
    return e;
  }
  *variance_log += (1 - f) / (n * f);
  double squares = 0;
  for (int c : by_eve) squares += double(c) * c;
  const double c = std::pow(double(n) / (n - 1), static_cast<double>(run.killed.size()) + 1);
  const double genealogy =
      (c * product * product / (double(n) * n) * squares - (c - 1) * e.p * e.p) / (e.p * e.p);
  *variance_log = std::max(*variance_log, genealogy);
  return e;
}

ProbabilityEstimate AmsSearch::EstimateFor(const std::vector<bool>& in_set) const {
  ProbabilityEstimate e;
  e.how =
      "adaptive multilevel splitting: per run the product of the levels' surviving fractions "
      "times the final particles' fraction in the set, the mean of the runs that reached "
      "failure, a log-normal 95% interval";
  std::vector<const Run*> counted;
  for (const Run& run : runs_) {
    if (run.converged() && !run.particles.empty()) counted.push_back(&run);
  }
  const bool biased = counted.empty();
  if (biased && !runs_.empty()) counted.push_back(&runs_.back());
  if (counted.empty()) return e;
  double sum = 0, variance = 0, hi_if_none = 0;
  int with = 0;
  for (const Run* run : counted) {
    double variance_log = 0;
    const ProbabilityEstimate r = RunEstimate(*run, in_set, &variance_log);
    if (!r.warning.empty()) {
      e.warning = r.warning;
      e.trusted = false;
    }
    sum += r.p;
    hi_if_none += r.hi;
    if (variance_log >= 0) {
      variance += r.p * r.p * variance_log;  // var p of the run, by the delta method
      ++with;
    }
  }
  const double runs = static_cast<double>(counted.size());
  e.p = sum / runs;
  if (with == 0 || e.p <= 0) {
    e.hi = hi_if_none / runs;
    e.trusted = false;
    if (e.warning.empty()) e.warning = "no final particle is in the set";
  } else {
    const double variance_log = variance / (runs * runs) / (e.p * e.p);
    const double half = 1.959963984540054 * std::sqrt(variance_log);
    e.lo = e.p * std::exp(-half);
    e.hi = std::min(1.0, e.p * std::exp(half));
  }
  if (biased) {
    e.trusted = false;
    e.warning = "the levels did not reach failure within the budget: the estimate is biased";
  }
  return e;
}

}  // namespace mend::campaign
