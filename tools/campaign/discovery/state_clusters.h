// The uncatalogued states outcome discovery finds, named (issue 21, section 3): clustered by
// their physical signature (the labeller's kind of state and the pads resting on the rock,
// sim/truth/outcome_labeller.h) and by their readings, each with the catalogued outcome MEND's
// analysis mistook it for; and, for the states of each kind that MEND took for a catalogued
// outcome against the states of that outcome, how well each test of the model and each probe
// read from the failure state (core/actions/outcome_probes.h) separates the two: the test
// that would have kept MEND from the mistake. Scoring only: built from the labels.
#ifndef MEND_TOOLS_CAMPAIGN_DISCOVERY_STATE_CLUSTERS_H_
#define MEND_TOOLS_CAMPAIGN_DISCOVERY_STATE_CLUSTERS_H_

#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "recovery/outcome_model.h"
#include "tools/campaign/discovery/outcome_discovery.h"
#include "tools/campaign/discovery/outcome_discovery_tables.h"

namespace mend::campaign {

// Uncatalogued failures of one kind, with the same pads on the rock and the same readings.
struct StateCluster {
  std::string kind;      // UncataloguedKind of the label's description
  std::string pads;      // OutcomeLabel::pads
  std::string readings;  // every test of the model in its order: "1", "0" or "-" (no reading)
  std::vector<int> trials;
  // what MEND's analysis answered (IdentifiedName: an outcome, "ambiguous", "anomaly")
  std::map<std::string, int> mistaken_for;
  // catalogued failures of the run with the same readings, by their label
  std::map<std::string, int> same_readings_as;
  // OutcomeLabel::reach_past_pads over the cluster (m)
  double reach_min = 0, reach_median = 0, reach_max = 0;
};

// How one test or probe read on the states of a kind and on those of an outcome.
struct ProbeSeparation {
  std::string test;
  bool probe = false;  // a probe (else one of the model's tests)
  EmpiricalCell on_kind, on_outcome;
  double mean_seconds = 0;  // simulated time per reading (0 for feedback tests)
  // |P(true | kind) - P(true | outcome)|: Youden's J of the better way to read it
  double separation() const { return std::abs(on_kind.fraction() - on_outcome.fraction()); }
};

// The states of a kind of uncatalogued state that MEND's analysis took for a catalogued
// outcome, against the states labelled with that outcome.
struct PairSeparation {
  std::string kind, outcome;
  int kind_states = 0;                 // of the kind, taken for the outcome
  int outcome_states = 0;              // labelled with the outcome
  std::vector<ProbeSeparation> tests;  // best separation first (then cheaper, then by name)
};

struct StateClusters {
  std::vector<StateCluster> clusters;       // largest first, then by kind, pads and readings
  std::vector<PairSeparation> pairs;        // by kind, then the most states taken first
  std::vector<std::string> readings_order;  // the tests `readings` spells, in its order
};

// Clusters the uncatalogued failures of `records` (whose tests are `model`'s).
StateClusters ClusterUncatalogued(const std::vector<DiscoveryRecord>& records,
                                  const recovery::OutcomeModel& model);

// discovery.json's "clusters" and "separations"; `snapshots`: kind -> image path.
nlohmann::json StateClustersJson(const StateClusters& clusters,
                                 const std::map<std::string, std::string>& snapshots);

// summary.md's sections on them.
void StateClustersMarkdown(const StateClusters& clusters,
                           const std::map<std::string, std::string>& snapshots,
                           std::ostringstream& md);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_DISCOVERY_STATE_CLUSTERS_H_
