// The thesis's scenarios, each as a trial whose injected error (through the normal error
// sources) produces the scenario's failure in physics: the five failure-reason scenarios
// (4.6.1-4.6.5) and one per catalogued outcome of multiple outcome analysis (5.2, 5.3).
#ifndef MEND_SIM_EPISODES_SCENARIOS_H_
#define MEND_SIM_EPISODES_SCENARIOS_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sim/episodes/trial.h"

namespace mend::sim {

struct Scenario {
  std::string name;            // "operational"
  std::string section;         // "4.6.1"
  std::string injected;        // the error source, in words
  std::string expected;        // what MEND should conclude, in words (thesis)
  std::string policy = "fra";  // the default --policy: "fra" (chapter 4), "mend" (chapter 5)
  std::string outcome;         // moa-* scenarios: the catalogued outcome set up, e.g. "LEFT-TOUCH"
};

// All scenarios, in thesis order.
const std::vector<Scenario>& Scenarios();

// The scenario named `name`, or null.
const Scenario* FindScenario(std::string_view name);

// The trial of `scenario` for `seed`, with scenes from `mjcf_dir`: the scene, the plan, the
// injected error, and what the seed varies besides (the rock's pose within +-2 cm and
// +-0.15 rad, servo errors and potentiometer offsets well below tolerance).
TrialConfig ScenarioTrial(const Scenario& scenario, uint64_t seed, const std::string& mjcf_dir);

}  // namespace mend::sim

#endif  // MEND_SIM_EPISODES_SCENARIOS_H_
