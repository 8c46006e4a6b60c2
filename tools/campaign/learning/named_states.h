// Uncatalogued states a learned model names (issue 21, section 3): a kind of state the labeller
// calls uncatalogued (sim/truth/outcome_labeller.h), added to the model as an outcome of its
// own with the probe that outcome discovery found to separate it (core/actions/outcome_probes.h)
// and, where MEND has no recovery for it, HUMAN-AID: an anomaly MEND now knows. The labeller is
// not changed: only the training records `mend learn` fits the model to are relabelled, and
// discovery scores the named outcome, on any seed, as the anomaly report it is.
#ifndef MEND_TOOLS_CAMPAIGN_LEARNING_NAMED_STATES_H_
#define MEND_TOOLS_CAMPAIGN_LEARNING_NAMED_STATES_H_

#include <string>
#include <vector>

#include "recovery/outcome_model.h"
#include "tools/campaign/discovery/outcome_discovery.h"

namespace mend::campaign {

struct NamedState {
  std::string outcome;  // the model's name for it, e.g. "LONG-ONE-TOUCH"
  std::string kind;     // UncataloguedKind of the labels it names
  std::string thesis;   // where the thesis shows it
  // the states it is taken for without the probe: the probe's ACQUIRE-WHEN runs while any of
  // these (or the state itself) remains
  std::vector<std::string> mistaken_for;
};

// The states mend learn names: Fig 5.8, one finger on a rock longer than the open hand, taken
// for DOUBLE-TOUCH (outcome discovery on training seeds 101 and 102).
const std::vector<NamedState>& NamedStates();

// `shipped` with the probe `probe` as an ACQUIRE test (cost 1 and entries 0 until learned)
// and each of `named` as an outcome (entries 0, RECOVERY HUMAN-AID), with an ACQUIRE-WHEN rule
// that runs the probe while the named outcome or what it is mistaken for remains; `probe`
// empty: no test added.
recovery::OutcomeModel WithNamedStates(const recovery::OutcomeModel& shipped,
                                       const std::string& probe,
                                       const std::vector<NamedState>& named);

// Relabels the uncatalogued failures of `records` whose kind one of `named` names with its
// outcome.
void NameStates(const std::vector<NamedState>& named, std::vector<DiscoveryRecord>* records);

// The simulated seconds `test` took, over the failures of `records` it was run in (0 if none).
double MeanSeconds(const std::vector<DiscoveryRecord>& records, const std::string& test);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_LEARNING_NAMED_STATES_H_
