#include "tools/campaign/discovery/outcome_discovery_tables.h"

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

void AddContradictions(const std::vector<DiscoveryRecord>& records, DiscoveryTables* tables) {
  for (std::size_t test = 0; test < tables->tests.size(); ++test) {
    for (std::size_t o = 0; o < tables->outcomes.size(); ++o) {
      const int model = tables->shipped[test][o];
      const EmpiricalCell& cell = tables->empirical[test][o];
      const bool against =
          (model == 1 && cell.true_count < cell.n) || (model == -1 && cell.true_count > 0);
      if (!against) continue;
      Contradiction c{tables->tests[test], tables->outcomes[o], model, cell.fraction(), cell.n, {}};
      for (const DiscoveryRecord& record : records) {
        if (record.kind != "action-failed" || record.observation.label.outcome != c.outcome)
          continue;
        for (const TestValue& v : record.observation.tests) {
          if (v.test == c.test && v.read() && v.value != (model == 1) &&
              c.trials.size() < kListedTrials) {
            c.trials.push_back(record.sample.index);
          }
        }
      }
      tables->contradictions.push_back(std::move(c));
    }
  }
}

// Whether the recoveries of outcomes `a` and `b` of `model` are the same steps.
bool SameRecovery(const recovery::OutcomeModel& model, const std::string& a, const std::string& b) {
  const recovery::OutcomeRecovery* ra = model.RecoveryOf(a);
  const recovery::OutcomeRecovery* rb = model.RecoveryOf(b);
  return ra != nullptr && rb != nullptr && recovery::RecoveryKey(*ra) == recovery::RecoveryKey(*rb);
}

// Whether an analysis answered a failure labelled `label` right: the label itself when it is
// catalogued; when it is not, an anomaly reported, by MOA ("anomaly") or by the recovery that
// followed the outcome MOA identified (`reported_later`, thesis 5.2.5).
bool Right(const MoaValue& moa, const std::string& label, bool catalogued, bool reported_later) {
  return catalogued ? IdentifiedName(moa) == label : moa.reported_anomaly() || reported_later;
}

// The frequencies (every record) and, for a trial whose action did not fail, the truth as it
// completed.
void CountFrequency(const DiscoveryRecord& record, DiscoveryTables* tables) {
  ++tables->frequencies[FrequencyKey(record)];
  if (record.kind == "no-failure" && record.observation.labelled) {
    ++tables->no_failure_truth[record.observation.label.outcome];
  }
}

// The direct MOA's answer on a failure of the action labelled `label` (at `outcome` in the
// model's list, -1 when uncatalogued): the confusion matrix, its accuracy over catalogued and
// over all failures, and the anomalies it (or the chain's recovery) reported.
void CountMoa(const DiscoveryRecord& record, const std::string& label, int outcome,
              const recovery::OutcomeModel& model, DiscoveryTables* tables) {
  const MoaValue& moa = *record.observation.moa;
  const bool catalogued = outcome >= 0;
  const std::string identified = IdentifiedName(moa);
  ++tables->confusion[label][identified];
  ++tables->all_cases;
  // the chain's recovery of what its MOA identified is the one that follows (the direct MOA's
  // identification is not carried out)
  const bool reported_later =
      record.observation.chain && record.observation.chain->anomaly_after_recovery();
  if (!catalogued) {
    ++tables->uncatalogued_cases;
    if (moa.reported_anomaly()) {
      ++tables->anomaly_reported;
      ++tables->anomaly_reported_by_moa;
    } else if (reported_later) {
      ++tables->anomaly_reported;
      ++tables->anomaly_reported_by_recovery;
    }
  }
  tables->all_correct += Right(moa, label, catalogued, reported_later);
  if (!catalogued) return;
  ++tables->moa_cases;
  if (identified == label) ++tables->moa_correct;
  // a set "A|B" shares one recovery: its first member's
  const std::string first = identified.substr(0, identified.find('|'));
  if (!moa.identified.empty() && SameRecovery(model, first, label)) ++tables->moa_same_recovery;
}

// MEND's whole chain on a failure of the action (`outcome` as in CountMoa).
void CountChain(const ChainValue& chain, const std::string& label, int outcome,
                DiscoveryTables* tables) {
  ++tables->chain_cases;
  if (chain.moa) ++tables->chain_reached_moa;
  if (outcome >= 0) {
    tables->chain_correct += chain.moa && IdentifiedName(*chain.moa) == label;
  } else if (chain.reported_anomaly()) {
    ++tables->chain_correct;
    ++tables->chain_anomalies_reported;
  }
}

// The tests read on a failure labelled with the catalogued `outcome`, into the empirical
// matrix.
void CountReadings(const DiscoveryRecord& record, int outcome, DiscoveryTables* tables) {
  for (const TestValue& reading : record.observation.tests) {
    const int test = IndexOf(tables->tests, reading.test);
    if (test < 0 || !reading.read()) continue;
    EmpiricalCell& cell = tables->empirical[test][outcome];
    ++cell.n;
    if (reading.value) ++cell.true_count;
  }
}

// The matrix the empirical one gives (DeriveEntry), its contradictions of the shipped one, and
// the minimal test sets of both.
void Derive(const std::vector<DiscoveryRecord>& records, DiscoveryTables* tables) {
  const std::size_t tests = tables->tests.size(), outcomes = tables->outcomes.size();
  tables->derived.assign(tests, std::vector<std::optional<int>>(outcomes));
  std::vector<std::vector<int>> derived_or_zero(tests, std::vector<int>(outcomes, 0));
  for (std::size_t test = 0; test < tests; ++test) {
    for (std::size_t outcome = 0; outcome < outcomes; ++outcome) {
      tables->derived[test][outcome] = DeriveEntry(tables->empirical[test][outcome]);
      derived_or_zero[test][outcome] = tables->derived[test][outcome].value_or(0);
    }
  }
  AddContradictions(records, tables);
  tables->min_tests = MinimumTestsOf(tables->tests, tables->outcomes, derived_or_zero);
  tables->shipped_min_tests = MinimumTestsOf(tables->tests, tables->outcomes, tables->shipped);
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
  DiscoveryTables tables;
  tables.outcomes = model.outcomes;
  for (const recovery::OutcomeTest& test : model.tests) {
    tables.tests.push_back(test.name);
    tables.shipped.push_back(test.entries);
  }
  tables.empirical.assign(tables.tests.size(), std::vector<EmpiricalCell>(tables.outcomes.size()));
  for (const std::string& outcome : tables.outcomes) tables.frequencies[outcome] = 0;
  tables.frequencies[kUncatalogued] = 0;
  tables.frequencies[kNoFailure] = 0;
  for (const DiscoveryRecord& record : records) {
    CountFrequency(record, &tables);
    if (record.kind != "action-failed") continue;
    const std::string& label = record.observation.label.outcome;
    const int outcome = IndexOf(tables.outcomes, label);
    if (outcome < 0) {
      tables.uncatalogued.push_back({record.sample.index,
                                     UncataloguedKind(record.observation.label.description),
                                     record.observation.label.description});
    }
    if (record.observation.moa) CountMoa(record, label, outcome, model, &tables);
    if (record.observation.chain) CountChain(*record.observation.chain, label, outcome, &tables);
    if (outcome >= 0) CountReadings(record, outcome, &tables);
  }
  Derive(records, &tables);
  return tables;
}

}  // namespace mend::campaign
