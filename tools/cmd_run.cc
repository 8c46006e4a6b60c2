#include "tools/cmd_run.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "core/exec/trace_printer.h"
#include "core/knowledge_loader.h"
#include "tools/atomic_file.h"
#include "tools/data_dir.h"
#include "tools/global_options.h"
#include "tools/trial_runner.h"
#include "tools/trial_video.h"

namespace mend::tools {
namespace {

struct RunOptions {
  std::string plan;
  std::vector<std::string> args;
  std::vector<std::string> plan_files;
  std::string kb;
  std::string scene;
  uint64_t seed = 1;
  bool trace = false;
  std::string json;
  std::string video;
  std::string policy = "fra";
  int budget = 3;
};

// The scene a plan runs in when --scene is not given: one with stations when it needs them.
std::string DefaultScene(const RunOptions& options) {
  bool stations = options.plan == "COLLECT";
  for (const std::string& arg : options.args) stations = stations || arg.rfind("STATION", 0) == 0;
  return stations ? "mjcf/collect.xml" : "mjcf/pickup.xml";
}

// The knowledge base and plans: --kb (or the shipped actions.kb), the shipped plans, and
// every --plan-file. Prints the diagnostics and returns nothing when any file has an error.
std::optional<core::Knowledge> LoadKnowledge(const std::filesystem::path& data_dir,
                                             const RunOptions& options) {
  std::vector<std::string> files = core::DefaultKnowledgeFiles(data_dir.string());
  if (!options.kb.empty()) files.front() = options.kb;  // the shipped actions.kb comes first
  files.insert(files.end(), options.plan_files.begin(), options.plan_files.end());
  core::Parsed<core::Knowledge> knowledge = core::LoadKnowledgeFiles(files);
  for (const core::Diagnostic& d : knowledge.diagnostics) {
    if (d.severity == core::DiagnosticSeverity::kError)
      std::cerr << core::FormatDiagnostic(d) << "\n";
  }
  if (!knowledge.ok()) return std::nullopt;
  return std::move(*knowledge.value);
}

int RunPlan(const GlobalOptions& global, const RunOptions& options) {
  const recovery::Policy policy = PolicyFromFlag(options.policy);
  const auto data_dir = FindDataDir(global.data_dir);
  std::optional<core::Knowledge> knowledge = LoadKnowledge(data_dir, options);
  if (!knowledge) return kExitBadInput;

  sim::TrialConfig config;
  config.scene =
      ResolveDataFile(data_dir, options.scene.empty() ? DefaultScene(options) : options.scene)
          .string();
  config.plan = options.plan;
  config.args = options.args;
  config.seed = options.seed;

  core::TracePrinter printer(std::cout);
  std::vector<core::ExecutiveObserver*> observers;
  if (options.trace) observers.push_back(&printer);
  std::unique_ptr<TrialVideo> video;
  sim::StepHook hook;
  if (!options.video.empty()) {
    video = std::make_unique<TrialVideo>(options.video);
    hook = [&](sim::World& world) { video->OnStep(world); };
  }
  // the outcome models are checked against --kb, so only policies that use them load them
  std::optional<recovery::OutcomeModels> models;
  if (policy == recovery::Policy::kMoa || policy == recovery::Policy::kMend) {
    models = LoadOutcomeModels(data_dir.string(), *knowledge);
    if (!models) return kExitBadInput;
  }
  recovery::PolicyOptions policy_options;
  policy_options.fra.max_patches = options.budget;
  if (models) policy_options.outcome_models = &*models;
  const PolicyRun run = RunWithPolicy(config, *knowledge, policy, policy_options, observers, hook);
  const sim::TrialResult& result = run.result;
  if (video) video->Finish();
  if (result.run.status == core::RunStatus::kBadInput) {
    for (const core::Diagnostic& d : result.run.diagnostics) {
      std::cerr << "mend run: error: " << d.message << "\n";
    }
    return kExitBadInput;
  }
  std::cout << FormatPolicyRun(run);
  if (!options.json.empty()) {
    WriteFileAtomically(options.json, PolicyRunToJson(config, run).dump(2) + "\n");
    std::cout << "wrote " << options.json << "\n";
  }
  if (video) std::cout << "wrote " << options.video << " (" << video->frames() << " frames)\n";
  return result.run.status == core::RunStatus::kAchieved ? kExitOk : kExitNotAchieved;
}

}  // namespace

void AddRunCommand(CLI::App* app, const GlobalOptions* global, int* exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = app->add_subcommand(
      "run",
      "Execute one plan with MEND in physics and print the final execution trace.\n"
      "Example: mend run --plan PICKUP --args ROCK1 --seed 1 --json out.json\n"
      "         mend run --plan COLLECT --args ROCK1 STATION1 --trace\n"
      "Failures go to the recovery policy (--policy): none aborts at the first failure; fra "
      "(the default) runs failure reason analysis and the PLAN-PATCHER; moa runs multiple "
      "outcome analysis (core/knowledge/outcomes/*.kb) and the identified outcome's recovery; "
      "mend runs FRA and lets DECIDER send COMPLEX reasons to MOA (thesis 5.5).\n"
      "Exit codes: 0 task achieved, 3 aborted / human aid needed, 2 bad input, 1 internal.");
  command->add_option("--plan", options->plan, "Plan (or action) to run, e.g. PICKUP")->required();
  command->add_option("--args", options->args, "Constant arguments, e.g. ROCK1 STATION1");
  command->add_option("--plan-file", options->plan_files, "Extra .plan files (repeatable)")
      ->check(CLI::ExistingFile);
  command->add_option("--kb", options->kb, "Knowledge base instead of core/knowledge/actions.kb")
      ->check(CLI::ExistingFile);
  command->add_option("--scene", options->scene,
                      "MJCF scene (default: mjcf/collect.xml for plans with a station, else "
                      "mjcf/pickup.xml)");
  command->add_option("--seed", options->seed, "Seed of the trial's error sources")
      ->capture_default_str();
  command->add_flag("--trace", options->trace,
                    "Print the flow of control and data between MEND and the operative modules");
  command->add_option("--json", options->json, "Write the final trace and status as JSON");
  command->add_option("--video", options->video,
                      "Record the trial from the overview camera (.avi, MJPG)");
  command->add_option("--policy", options->policy, "Recovery policy: none, fra, moa or mend")
      ->capture_default_str();
  command->add_option("--budget", options->budget, "Recovery patches allowed per trial")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  command->callback([=] { *exit_code = RunPlan(*global, *options); });
}

}  // namespace mend::tools
