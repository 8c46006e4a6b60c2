// What an outcome discovery campaign (tools/campaign/discovery/outcome_discovery.h) says about an
// outcome model: how often each outcome really happened, the empirical test matrix (how often each
// test read true in each labelled outcome), the matrix derived from it, where it contradicts the
// shipped model, the minimum test set of the derived matrix, and how well MEND's analysis did.
#ifndef MEND_TOOLS_CAMPAIGN_DISCOVERY_OUTCOME_DISCOVERY_TABLES_H_
#define MEND_TOOLS_CAMPAIGN_DISCOVERY_OUTCOME_DISCOVERY_TABLES_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "recovery/outcome_model.h"
#include "tools/campaign/discovery/outcome_discovery.h"

namespace mend::campaign {

// The derived entry is 1 when at least this fraction of the readings were true ...
inline constexpr double kDerivedTrue = 0.95;
// ... -1 when at most this fraction were, 0 in between, and null with no reading.
inline constexpr double kDerivedFalse = 0.05;

// The frequencies' keys for trials that did not label a failure of the action.
inline constexpr const char* kNoFailure = "no-failure";
inline constexpr const char* kNotExecuted = "not-executed";
inline constexpr const char* kOtherFailure = "other-failure";
inline constexpr const char* kSimulationFault = "simulation-fault";
inline constexpr const char* kTrialError = "error";
inline constexpr const char* kUncatalogued = "uncatalogued";

// How often a test read true in one outcome (only trials where it was read count).
struct EmpiricalCell {
  int true_count = 0;
  int n = 0;
  double fraction() const { return n == 0 ? 0.0 : static_cast<double>(true_count) / n; }
};

// The rule: 1 if fraction >= kDerivedTrue, -1 if <= kDerivedFalse, 0 otherwise; none if n == 0.
std::optional<int> DeriveEntry(const EmpiricalCell& cell);

// A shipped entry that physics disagreed with: 1 but some trial read false, or -1 but some
// read true.
struct Contradiction {
  std::string test, outcome;
  int model = 0;
  double empirical_fraction = 0;
  int n = 0;
  std::vector<int> trials;  // the trials that read against the model (first few)
};

struct UncataloguedState {
  int trial = 0;
  std::string kind;  // UncataloguedKind(description)
  std::string description;
};

// The minimum test collection of a matrix (recovery/test_selection.h, exact).
struct MinimumTests {
  std::vector<std::string> tests;
  bool sufficient = false;  // the whole matrix separates every pair of outcomes
  bool optimal = false;
  std::vector<std::pair<std::string, std::string>> unseparated;  // pairs no test separates
};

struct DiscoveryTables {
  std::vector<std::string> outcomes;  // the model's, in its order
  std::vector<std::string> tests;     // the model's, in its order
  // label -> trials: catalogued outcomes and "uncatalogued" for failures of the action; the
  // other keys above for the rest. Every outcome of the model appears, with 0 if unseen.
  std::map<std::string, int> frequencies;
  // no-failure trials by the truth as the action completed: an OUTSIDE-GRASP here went
  // untriggered (thesis 4.6.4), MOA never saw it
  std::map<std::string, int> no_failure_truth;
  std::vector<std::vector<EmpiricalCell>> empirical;            // [test][outcome]
  std::vector<std::vector<std::optional<int>>> derived;         // [test][outcome]
  std::vector<std::vector<int>> shipped;                        // [test][outcome]
  std::vector<Contradiction> contradictions;                    // in test, then outcome order
  std::vector<UncataloguedState> uncatalogued;                  // by trial
  std::map<std::string, std::map<std::string, int>> confusion;  // label -> identified -> count
  int moa_cases = 0;    // MOA ran and the label is catalogued
  int moa_correct = 0;  // ... and identified the label
  // ... and identified an outcome (or a set, "A|B") whose recovery (Fig 5.7) is the label's:
  // MEND would have done the right thing
  int moa_same_recovery = 0;
  double moa_accuracy() const { return moa_cases == 0 ? 0.0 : double(moa_correct) / moa_cases; }
  double moa_recovery_accuracy() const {
    return moa_cases == 0 ? 0.0 : double(moa_same_recovery) / moa_cases;
  }
  // Over every failure of the action where MOA ran, catalogued or not: right when MOA
  // identified a catalogued label, or, for an uncatalogued state, reported an anomaly
  // (MoaValue::reported_anomaly: "anomaly", or an outcome whose recovery is HUMAN-AID) or (with
  // the chain) identified an outcome whose recovery then asked for human aid (thesis 5.2.5:
  // the recovery of a catalogued case that is not the situation fails).
  int all_cases = 0;
  int all_correct = 0;
  double moa_accuracy_all() const { return all_cases == 0 ? 0.0 : double(all_correct) / all_cases; }
  // The uncatalogued failures where MOA ran, and those reported as anomalies: by MOA (every
  // outcome eliminated, or one whose recovery is HUMAN-AID identified), or by the recovery that
  // followed the chain's identification.
  int uncatalogued_cases = 0;
  int anomaly_reported = 0;
  int anomaly_reported_by_moa = 0;
  int anomaly_reported_by_recovery = 0;
  double anomaly_recall() const {
    return uncatalogued_cases == 0 ? 0.0 : double(anomaly_reported) / uncatalogued_cases;
  }
  // MEND's whole chain (FRA, DECIDER, MOA; `discover --policy mend`), over every failure of
  // the action it ran on: right when its MOA identified a catalogued label, or, for an
  // uncatalogued state, when it reported an anomaly (ChainValue::reported_anomaly: its MOA,
  // its first decision or the recovery that followed asked for human aid). A chain that
  // never reached MOA identified no catalogued label.
  int chain_cases = 0;
  int chain_correct = 0;
  int chain_reached_moa = 0;
  int chain_anomalies_reported = 0;  // the uncatalogued states of chain_correct
  double chain_accuracy() const {
    return chain_cases == 0 ? 0.0 : double(chain_correct) / chain_cases;
  }
  MinimumTests min_tests;          // of the derived matrix, null entries as 0
  MinimumTests shipped_min_tests;  // of the shipped matrix, for comparison
};

// What MOA concluded, as the confusion matrix names it: the outcome, or "ambiguous" /
// "anomaly" (none identified).
std::string IdentifiedName(const MoaValue& moa);

// Tabulates `records` against `model`.
DiscoveryTables TabulateDiscovery(const std::vector<DiscoveryRecord>& records,
                                  const recovery::OutcomeModel& model);

// The exact minimum test set of `entries` ([test][outcome], 1/-1/0) over `tests` x
// `outcomes`.
MinimumTests MinimumTestsOf(const std::vector<std::string>& tests,
                            const std::vector<std::string>& outcomes,
                            const std::vector<std::vector<int>>& entries);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_DISCOVERY_OUTCOME_DISCOVERY_TABLES_H_
