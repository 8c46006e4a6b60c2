#include "tools/cli/cmd_scenario.h"

#include <iostream>
#include <memory>

#include "core/knowledge_loader.h"
#include "core/suggest.h"
#include "sim/episodes/scenarios.h"
#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/io/data_dir.h"
#include "tools/campaign/records/policy_run_json.h"
#include "tools/campaign/trial/policy_run.h"
#include "tools/cli/campaign_setup.h"
#include "tools/cli/global_options.h"
#include "tools/cli/option_checks.h"
#include "tools/cli/policy_run_text.h"

namespace mend::tools {
namespace {

struct ScenarioOptions {
  std::string name;
  std::string policy;  // empty: the scenario's default
  uint64_t seed = 1;
  int budget = 3;
  std::string json;
  std::string dot;
};

const sim::Scenario& FindOrThrow(const std::string& name) {
  if (const sim::Scenario* scenario = sim::FindScenario(name)) return *scenario;
  std::vector<std::string> names;
  for (const sim::Scenario& s : sim::Scenarios()) names.push_back(s.name);
  std::string message = "unknown scenario '" + name + "'" + core::DidYouMean(name, names);
  std::string all;
  for (const std::string& n : names) all += (all.empty() ? "" : ", ") + n;
  throw campaign::UsageError(message + " (scenarios: " + all + ")");
}

int RunScenario(const GlobalOptions& global, const ScenarioOptions& options) {
  const sim::Scenario& scenario = FindOrThrow(options.name);
  const std::string policy_name = options.policy.empty() ? scenario.policy : options.policy;
  CheckRegisteredPolicy(policy_name);
  if (!options.json.empty()) campaign::CheckOutputFile(options.json);
  if (!options.dot.empty()) campaign::CheckOutputFile(options.dot);
  const auto data_dir = campaign::FindDataDir(global.data_dir);
  const ShippedKnowledge shipped = LoadShippedKnowledge(data_dir);
  const core::Knowledge* knowledge = &shipped.knowledge;
  const recovery::OutcomeModels* models = &shipped.models;
  const sim::TrialConfig config =
      sim::ScenarioTrial(scenario, options.seed, (data_dir / "mjcf").string());
  std::cout << "scenario " << scenario.name << " (thesis " << scenario.section << "), seed "
            << options.seed << ", policy " << policy_name << "\n"
            << "  injected: " << scenario.injected << "\n"
            << "  thesis:   " << scenario.expected << "\n";
  recovery::PolicyOptions policy_options;
  policy_options.fra.max_patches = options.budget;
  policy_options.outcome_models = &*models;
  campaign::PolicyRun run =
      campaign::RunWithPolicy(config, *knowledge, policy_name, policy_options, {});
  std::cout << FormatPolicyRun(run);
  if (!options.json.empty()) {
    nlohmann::json record = campaign::PolicyRunToJson(config, run);
    record["scenario"] = scenario.name;
    record["section"] = scenario.section;
    campaign::WriteOutputFile(options.json, record.dump(2) + "\n");
    if (options.json != campaign::kStdout) std::cout << "wrote " << options.json << "\n";
  }
  if (!options.dot.empty()) {
    for (const std::string& file : WriteFailureTreeDot(run, options.dot)) {
      std::cout << "wrote " << file << "\n";
    }
  }
  return kExitOk;  // the scenario ran to its end; its status is in the output
}

}  // namespace

void AddScenarioCommand(CLI::App* app, const GlobalOptions* global, int* exit_code) {
  auto options = std::make_shared<ScenarioOptions>();
  std::string names;
  for (const sim::Scenario& s : sim::Scenarios()) {
    names += "\n  " + s.name + " (" + s.section + "): " + s.injected;
  }
  CLI::App* command = app->add_subcommand(
      "scenario",
      "Reproduce one of the thesis's scenarios in physics: inject the error, run the plan, and "
      "print the failure tree, the explanation chosen, the tests multiple outcome analysis ran "
      "with what each eliminated, the outcome identified, the patched plan and the final "
      "status. Exits 0 when the scenario ran to its end, whatever the task's "
      "status; 2 on bad input. Scenarios:" +
          names);
  command->add_option("NAME", options->name, "Scenario name")->required();
  command->add_option("--policy", options->policy,
                      "Recovery policy: " + RegisteredPoliciesHelp() +
                          " (default: fra "
                          "for the failure-reason scenarios, mend for the moa-* ones)");
  AddSeedOption(command, &options->seed,
                "Seed of the rest of the world (the injected error dominates)");
  command->add_option("--budget", options->budget, "Recovery patches allowed per trial")
      ->transform(IntegerIn(0, 100))
      ->capture_default_str();
  command->add_option(
      "--json", options->json,
      "Write the record as JSON (- for stdout; a link is written through to its file)");
  command->add_option("--dot", options->dot,
                      "Write the last failure tree as Graphviz DOT (and .svg if dot is found)");
  command->callback([=] { *exit_code = RunScenario(*global, *options); });
}

}  // namespace mend::tools
