// What the scenario tests of the binary share (scenario_cli_test.cc, moa_scenario_cli_test.cc):
// each expected ending of a scenario on each of several seeds as a parameterised case, the
// case's test name, and the record `mend scenario NAME --seed S --json FILE` writes.
#ifndef MEND_TESTS_TOOLS_SCENARIO_CASES_H_
#define MEND_TESTS_TOOLS_SCENARIO_CASES_H_

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "tests/tools/cli_runner.h"

namespace mend::tools::testing {

// One scenario's expectations (a struct with a `const char* scenario`) on one seed.
template <typename Expected>
struct ScenarioCase {
  Expected expected;
  uint64_t seed = 1;
};

template <typename Expected>
void PrintTo(const ScenarioCase<Expected>& c, std::ostream* out) {
  *out << c.expected.scenario << " seed " << c.seed;
}

// Every expectation on every seed, in that order.
template <typename Expected, std::size_t N>
std::vector<ScenarioCase<Expected>> ScenarioCases(const std::vector<Expected>& expectations,
                                                  const std::array<uint64_t, N>& seeds) {
  std::vector<ScenarioCase<Expected>> cases;
  for (const Expected& expected : expectations) {
    for (uint64_t seed : seeds) cases.push_back({expected, seed});
  }
  return cases;
}

// "moa-left-touch" on seed 3 -> "moa_left_touch_seed3".
struct ScenarioCaseName {
  template <typename Info>
  std::string operator()(const Info& info) const {
    std::string name = info.param.expected.scenario;
    for (char& c : name) c = c == '-' ? '_' : c;
    return name + "_seed" + std::to_string(info.param.seed);
  }
};

struct ScenarioRun {
  CliResult cli;          // the exit code and what it printed
  nlohmann::json record;  // what --json wrote; null when it wrote nothing
};

// Runs `mend scenario SCENARIO --seed SEED --json FILE` and reads FILE (then removes it).
inline ScenarioRun RunScenario(const std::string& scenario, uint64_t seed) {
  namespace fs = std::filesystem;
  const std::string tag = scenario + "_" + std::to_string(seed);
  const fs::path out = fs::temp_directory_path() / ("mend_scenario_" + tag + ".json");
  fs::remove(out);
  ScenarioRun run;
  run.cli = RunMend("scenario " + scenario + " --seed " + std::to_string(seed) + " --json " +
                    out.string());
  if (std::ifstream in(out); in) run.record = nlohmann::json::parse(in);
  fs::remove(out);
  return run;
}

}  // namespace mend::tools::testing

#endif  // MEND_TESTS_TOOLS_SCENARIO_CASES_H_
