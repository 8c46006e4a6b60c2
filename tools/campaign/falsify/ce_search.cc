#include "tools/campaign/falsify/ce_search.h"

#include <algorithm>
#include <cmath>

#include "tools/campaign/falsify/normal_math.h"

namespace mend::campaign {
namespace {

double NominalLogDensity(const Latent& z) {
  double sum = 0;
  for (double v : z) sum += NormalLogDensity(v);
  return sum;
}

// Below this effective number of weighted counterexamples an estimate is not trusted.
constexpr double kMinEss = 10;

}  // namespace

CeSearch::CeSearch(const LatentSpace& space, const SearchOptions& options, bool fit)
    : space_(space), options_(options), fit_(fit) {
  families_.push_back(GaussianFamily::Nominal(space.dims()));
}

std::vector<Latent> CeSearch::Propose(int left) {
  const int iteration = static_cast<int>(counts_.size());
  const int n = std::min(left, options_.ce_samples);
  std::mt19937_64 rng = SearchStream(options_.seed, static_cast<uint64_t>(iteration));
  proposed_.clear();
  for (int i = 0; i < n; ++i) proposed_.push_back(families_.back().Sample(rng));
  return proposed_;
}

std::vector<std::optional<double>> CeSearch::LastWeights() const {
  std::vector<std::optional<double>> weights;
  const bool nominal = !fit_ || counts_.empty();  // exactly 1: the nominal distribution itself
  for (const Latent& z : proposed_) {
    if (nominal) {
      weights.push_back(1.0);
      continue;
    }
    weights.push_back(std::exp(NominalLogDensity(z) - families_.back().LogDensity(z)));
  }
  return weights;
}

void CeSearch::Observe(const std::vector<Observed>& trials) {
  const int iteration = static_cast<int>(counts_.size());
  counts_.push_back(static_cast<int>(trials.size()));
  for (const Observed& t : trials) {
    trials_.push_back(t);
    iteration_of_.push_back(iteration);
  }
  std::vector<double> objectives;
  int counterexamples = 0;
  for (const Observed& t : trials) {
    objectives.push_back(t.objective);
    counterexamples += t.objective < 0;
  }
  std::sort(objectives.begin(), objectives.end());
  double level = 0;
  int elites = 0;
  if (!objectives.empty()) {
    const int k = std::max(1, static_cast<int>(std::ceil(options_.elite * objectives.size())));
    level = std::max(objectives[std::min<size_t>(k, objectives.size()) - 1], 0.0);
    // the elites weighted by nominal / proposal density: the fit moves toward the nominal
    // distribution restricted to the elite region (the zero-variance density once the level
    // is 0), not toward wherever this iteration's proposal happened to put its elites
    std::vector<Latent> points;
    std::vector<double> log_weights;
    for (const Observed& t : trials) {
      if (t.objective > level) continue;
      points.push_back(t.z);
      log_weights.push_back(NominalLogDensity(t.z) - families_.back().LogDensity(t.z));
    }
    elites = static_cast<int>(points.size());
    if (fit_) {
      const double top = *std::max_element(log_weights.begin(), log_weights.end());
      std::vector<double> weights;
      for (double w : log_weights) weights.push_back(std::exp(w - top));
      families_.push_back(GaussianFamily::Fit(points, weights, families_.back(), options_.fit));
    } else {
      families_.push_back(families_.back());
    }
  }
  progress_ = {{"iteration", iteration},
               {"trials", trials.size()},
               {"counterexamples", counterexamples},
               {"lowest", objectives.empty() ? 0.0 : objectives.front()},
               {"level", level},
               {"elites", elites}};
  nlohmann::json proposal = nlohmann::json::object();
  const GaussianFamily& next = families_.back();
  for (int d = 0; d < space_.dims(); ++d) {
    proposal[space_.Key(d)] = {next.mean()[d], next.Sigma(d)};
  }
  if (fit_) progress_["next"] = proposal;  // the next iteration's [mean, sigma] per score
}

nlohmann::json CeSearch::Progress() const {
  return progress_;
}

std::vector<double> CeSearch::Weights() const {
  const double total = static_cast<double>(trials_.size());
  std::vector<double> weights;
  for (const Observed& t : trials_) {
    if (!fit_) {
      weights.push_back(1);
      continue;
    }
    const double nominal = NominalLogDensity(t.z);
    // log of sum_t (n_t / N) q_t(z) / nominal(z), summed stably
    std::vector<double> terms;
    for (size_t s = 0; s < counts_.size(); ++s) {
      if (counts_[s] == 0) continue;
      terms.push_back(std::log(counts_[s] / total) + families_[s].LogDensity(t.z) - nominal);
    }
    const double top = *std::max_element(terms.begin(), terms.end());
    double sum = 0;
    for (double v : terms) sum += std::exp(v - top);
    weights.push_back(std::exp(-(top + std::log(sum))));
  }
  return weights;
}

ProbabilityEstimate CeSearch::EstimateFor(const std::vector<bool>& in_set) const {
  const int n = static_cast<int>(trials_.size());
  if (!fit_) {
    int k = 0;
    for (int i = 0; i < n; ++i) k += in_set.at(i);
    return WilsonEstimate(k, n);
  }
  ProbabilityEstimate e;
  e.how =
      "importance weights of every iteration's trials (the balance heuristic over the search "
      "distributions), a normal 95% interval from their variance";
  if (n == 0) return e;
  const std::vector<double> w = Weights();
  double sum = 0, sum_w = 0, sum_w2 = 0;
  for (int i = 0; i < n; ++i) {
    if (!in_set.at(i)) continue;
    sum += w[i];
    sum_w += w[i];
    sum_w2 += w[i] * w[i];
  }
  e.p = sum / n;
  double variance = 0;
  for (int i = 0; i < n; ++i) {
    const double y = in_set[i] ? w[i] : 0;
    variance += (y - e.p) * (y - e.p);
  }
  variance /= std::max(1, n - 1) * double(n);
  const double half = 1.959963984540054 * std::sqrt(variance);
  e.lo = std::max(0.0, e.p - half);
  e.hi = std::min(1.0, e.p + half);
  e.ess = sum_w2 > 0 ? sum_w * sum_w / sum_w2 : 0;
  if (*e.ess < kMinEss) {
    e.trusted = false;
    char text[160];
    std::snprintf(text, sizeof text,
                  "the effective sample size of the weighted counterexamples is %.1f, below %.0f: "
                  "too few to trust the interval",
                  *e.ess, kMinEss);
    e.warning = text;
  }
  return e;
}

}  // namespace mend::campaign
