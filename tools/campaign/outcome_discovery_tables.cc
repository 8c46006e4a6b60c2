#include "tools/campaign/outcome_discovery_tables.h"

#include <algorithm>

#include "recovery/test_matrix.h"
#include "recovery/test_selection.h"

namespace mend::campaign {
namespace {

// Trials listed per contradiction, at most.
constexpr std::size_t kListedTrials = 10;

int IndexOf(const std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

// The frequencies' key of a record.
std::string FrequencyKey(const DiscoveryRecord& record) {
  if (record.kind == "action-failed") return record.observation.label.outcome;
  if (record.kind == "no-failure") return kNoFailure;
  if (record.kind == "not-executed") return kNotExecuted;
  if (record.kind == "other-failure") return kOtherFailure;
  if (record.kind == "simulation-fault") return kSimulationFault;
  return kTrialError;
}

void AddContradictions(const std::vector<DiscoveryRecord>& records, DiscoveryTables* t) {
  for (std::size_t test = 0; test < t->tests.size(); ++test) {
    for (std::size_t o = 0; o < t->outcomes.size(); ++o) {
      const int model = t->shipped[test][o];
      const EmpiricalCell& cell = t->empirical[test][o];
      const bool against =
          (model == 1 && cell.true_count < cell.n) || (model == -1 && cell.true_count > 0);
      if (!against) continue;
      Contradiction c{t->tests[test], t->outcomes[o], model, cell.fraction(), cell.n, {}};
      for (const DiscoveryRecord& r : records) {
        if (r.kind != "action-failed" || r.observation.label.outcome != c.outcome) continue;
        for (const TestValue& v : r.observation.tests) {
          if (v.test == c.test && v.read() && v.value != (model == 1) &&
              c.trials.size() < kListedTrials) {
            c.trials.push_back(r.sample.index);
          }
        }
      }
      t->contradictions.push_back(std::move(c));
    }
  }
}

// Whether the recoveries of outcomes `a` and `b` of `model` are the same steps.
bool SameRecovery(const recovery::OutcomeModel& model, const std::string& a, const std::string& b) {
  const recovery::OutcomeRecovery* ra = model.RecoveryOf(a);
  const recovery::OutcomeRecovery* rb = model.RecoveryOf(b);
  if (ra == nullptr || rb == nullptr || ra->steps.size() != rb->steps.size()) return false;
  for (std::size_t i = 0; i < ra->steps.size(); ++i) {
    if (ra->steps[i].name != rb->steps[i].name || ra->steps[i].args != rb->steps[i].args) {
      return false;
    }
  }
  return true;
}

// Whether an analysis answered a failure labelled `label` right: the label itself when it is
// catalogued; when it is not, an anomaly reported, by MOA ("anomaly") or by the recovery that
// followed the outcome MOA identified (`reported_later`, thesis 5.2.5).
bool Right(const MoaValue& moa, const std::string& label, bool catalogued, bool reported_later) {
  return catalogued ? IdentifiedName(moa) == label : moa.result == "anomaly" || reported_later;
}

}  // namespace

std::optional<int> DeriveEntry(const EmpiricalCell& cell) {
  if (cell.n == 0) return std::nullopt;
  const double f = cell.fraction();
  if (f >= kDerivedTrue) return 1;
  if (f <= kDerivedFalse) return -1;
  return 0;
}

std::string IdentifiedName(const MoaValue& moa) {
  return moa.identified.empty() ? moa.result : moa.identified;
}

MinimumTests MinimumTestsOf(const std::vector<std::string>& tests,
                            const std::vector<std::string>& outcomes,
                            const std::vector<std::vector<int>>& entries) {
  recovery::TestMatrix matrix;
  matrix.tests = tests;
  matrix.outcomes = outcomes;
  matrix.entries = entries;
  matrix.costs.assign(tests.size(), 1.0);
  matrix.priors.assign(outcomes.size(), 1.0);
  MinimumTests result;
  for (auto [a, b] : recovery::UnseparatedPairs(matrix)) {
    result.unseparated.emplace_back(outcomes[a], outcomes[b]);
  }
  result.sufficient = result.unseparated.empty();
  const recovery::TestSelection selection = recovery::MinimumTestSet(matrix);
  for (int test : selection.tests) result.tests.push_back(tests[test]);
  result.optimal = selection.optimal;
  return result;
}

DiscoveryTables TabulateDiscovery(const std::vector<DiscoveryRecord>& records,
                                  const recovery::OutcomeModel& model) {
  DiscoveryTables t;
  t.outcomes = model.outcomes;
  for (const recovery::OutcomeTest& test : model.tests) {
    t.tests.push_back(test.name);
    t.shipped.push_back(test.entries);
  }
  const std::size_t nt = t.tests.size(), no = t.outcomes.size();
  t.empirical.assign(nt, std::vector<EmpiricalCell>(no));
  for (const std::string& outcome : t.outcomes) t.frequencies[outcome] = 0;
  t.frequencies[kUncatalogued] = 0;
  t.frequencies[kNoFailure] = 0;
  for (const DiscoveryRecord& r : records) {
    ++t.frequencies[FrequencyKey(r)];
    if (r.kind == "no-failure" && r.observation.labelled) {
      ++t.no_failure_truth[r.observation.label.outcome];
    }
    if (r.kind != "action-failed") continue;
    const std::string& label = r.observation.label.outcome;
    const int o = IndexOf(t.outcomes, label);
    if (o < 0) {
      t.uncatalogued.push_back({r.sample.index, UncataloguedKind(r.observation.label.description),
                                r.observation.label.description});
    }
    if (r.observation.moa) {
      const std::string identified = IdentifiedName(*r.observation.moa);
      ++t.confusion[label][identified];
      ++t.all_cases;
      // the chain's recovery of what its MOA identified is the one that follows (the direct
      // MOA's identification is not carried out)
      const bool reported_later =
          r.observation.chain && r.observation.chain->anomaly_after_recovery();
      if (o < 0) {
        ++t.uncatalogued_cases;
        if (r.observation.moa->result == "anomaly") {
          ++t.anomaly_reported;
          ++t.anomaly_reported_by_moa;
        } else if (reported_later) {
          ++t.anomaly_reported;
          ++t.anomaly_reported_by_recovery;
        }
      }
      t.all_correct += Right(*r.observation.moa, label, o >= 0, reported_later);
      if (o >= 0) {
        ++t.moa_cases;
        if (identified == label) ++t.moa_correct;
        // a set "A|B" shares one recovery: its first member's
        const std::string first = identified.substr(0, identified.find('|'));
        if (!r.observation.moa->identified.empty() && SameRecovery(model, first, label)) {
          ++t.moa_same_recovery;
        }
      }
    }
    if (r.observation.chain) {
      const ChainValue& chain = *r.observation.chain;
      ++t.chain_cases;
      if (chain.moa) ++t.chain_reached_moa;
      if (o >= 0) {
        t.chain_correct += chain.moa && IdentifiedName(*chain.moa) == label;
      } else if (chain.reported_anomaly()) {
        ++t.chain_correct;
        ++t.chain_anomalies_reported;
      }
    }
    if (o < 0) continue;
    for (const TestValue& v : r.observation.tests) {
      const int test = IndexOf(t.tests, v.test);
      if (test < 0 || !v.read()) continue;
      EmpiricalCell& cell = t.empirical[test][o];
      ++cell.n;
      if (v.value) ++cell.true_count;
    }
  }
  t.derived.assign(nt, std::vector<std::optional<int>>(no));
  std::vector<std::vector<int>> derived_or_zero(nt, std::vector<int>(no, 0));
  for (std::size_t test = 0; test < nt; ++test) {
    for (std::size_t o = 0; o < no; ++o) {
      t.derived[test][o] = DeriveEntry(t.empirical[test][o]);
      derived_or_zero[test][o] = t.derived[test][o].value_or(0);
    }
  }
  AddContradictions(records, &t);
  t.min_tests = MinimumTestsOf(t.tests, t.outcomes, derived_or_zero);
  t.shipped_min_tests = MinimumTestsOf(t.tests, t.outcomes, t.shipped);
  return t;
}

}  // namespace mend::campaign
