#include "tools/campaign/learning/named_states.h"

#include "tools/campaign/discovery/outcome_discovery_tables.h"

namespace mend::campaign {

const std::vector<NamedState>& NamedStates() {
  static const std::vector<NamedState> states = {{"LONG-ONE-TOUCH",
                                                  "one finger on a rock longer than the open hand",
                                                  "Fig 5.8",
                                                  {"DOUBLE-TOUCH"}}};
  return states;
}

recovery::OutcomeModel WithNamedStates(const recovery::OutcomeModel& shipped,
                                       const std::string& probe,
                                       const std::vector<NamedState>& named) {
  recovery::OutcomeModel model = shipped;
  for (const NamedState& state : named) {
    model.outcomes.push_back(state.outcome);
    for (recovery::OutcomeTest& test : model.tests) test.entries.push_back(0);
    recovery::OutcomeRecovery aid;
    aid.outcome = state.outcome;
    aid.human_aid = true;
    model.recoveries.push_back(aid);
  }
  if (probe.empty()) return model;
  recovery::OutcomeTest test;
  test.name = probe;
  test.kind = recovery::OutcomeTest::Kind::kAcquire;
  test.cost = 1;
  test.entries.assign(model.outcomes.size(), 0);
  model.tests.push_back(test);
  for (const NamedState& state : named) {
    recovery::AcquireRule rule;
    rule.test = probe;
    rule.if_any = state.mistaken_for;
    rule.if_any.push_back(state.outcome);
    model.rules.push_back(rule);
  }
  return model;
}

void NameStates(const std::vector<NamedState>& named, std::vector<DiscoveryRecord>* records) {
  for (DiscoveryRecord& record : *records) {
    sim::OutcomeLabel& label = record.observation.label;
    if (record.kind != "action-failed" || label.outcome != kUncatalogued) continue;
    const std::string kind = UncataloguedKind(label.description);
    for (const NamedState& state : named) {
      if (state.kind == kind) label.outcome = state.outcome;
    }
  }
}

double MeanSeconds(const std::vector<DiscoveryRecord>& records, const std::string& test) {
  double seconds = 0;
  int n = 0;
  for (const DiscoveryRecord& record : records) {
    if (record.kind != "action-failed") continue;
    const TestValue* v = FindReading(record.observation, test);
    if (v == nullptr || !v->read()) continue;
    seconds += v->seconds;
    ++n;
  }
  return n == 0 ? 0 : seconds / n;
}

}  // namespace mend::campaign
