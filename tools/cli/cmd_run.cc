#include "tools/cli/cmd_run.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "core/exec/trace_printer.h"
#include "core/knowledge_loader.h"
#include "tools/campaign/external/external_recovery_handler.h"
#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/io/data_dir.h"
#include "tools/campaign/records/policy_run_json.h"
#include "tools/campaign/runner/campaign_trial.h"
#include "tools/campaign/trial/outcome_models.h"
#include "tools/cli/campaign_setup.h"
#include "tools/cli/global_options.h"
#include "tools/cli/option_checks.h"
#include "tools/cli/policy_run_text.h"
#include "tools/cli/trial_video.h"

namespace mend::tools {
namespace {

struct RunOptions {
  std::string plan;
  std::vector<std::string> args;
  std::vector<std::string> plan_files;
  std::string kb;
  std::string scene;
  uint64_t seed = 1;
  bool seed_given = false;
  bool trace = false;
  std::string json;
  std::string video;
  std::string policy = "fra";
  int budget = 3;
  std::string config;         // a campaign config: run its trial `trial` (a replay)
  std::string outcome_model;  // --outcome-model FILE
  int trial = -1;
  std::string policy_command;  // --policy-command "python3 my_policy.py": an external policy
  double decision_timeout_s = 10;
};

// The external policy of --policy-command, named "external": its words split at spaces, run
// in the current folder.
campaign::ExternalPolicySpec CommandPolicy(const RunOptions& options) {
  campaign::ExternalPolicySpec spec;
  spec.name = "external";
  std::istringstream words(options.policy_command);
  for (std::string word; words >> word;) spec.command.push_back(word);
  if (spec.command.empty()) throw campaign::UsageError("--policy-command: give the program to run");
  spec.dir = std::filesystem::current_path().string();
  spec.decision_timeout_s = options.decision_timeout_s;
  return spec;
}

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

// What watches a run without changing it: the --trace printer and the --video recorder.
struct Watchers {
  explicit Watchers(const RunOptions& options) : printer(std::cout) {
    if (options.trace) observers.push_back(&printer);
    if (!options.video.empty()) {
      video = std::make_unique<TrialVideo>(options.video);
      hook = [this](sim::World& world) { video->OnStep(world); };
    }
  }
  core::TracePrinter printer;
  std::vector<core::ExecutiveObserver*> observers;
  std::unique_ptr<TrialVideo> video;
  sim::StepHook hook;
};

// `mend run --config FILE --trial K`: trial K of that campaign under --policy, with the
// campaign's record (exactly the line results.jsonl holds for it) on stdout or in --json.
int RunCampaignTrialCommand(const GlobalOptions& global, const RunOptions& options) {
  if (options.trial < 0) throw campaign::UsageError("--config needs --trial K (K >= 0)");
  const auto data_dir = campaign::FindDataDir(global.data_dir);
  CampaignFlags flags;
  flags.config = options.config;
  if (options.seed_given) flags.seed = options.seed;
  flags.outcome_model = options.outcome_model;
  campaign::CampaignConfig config = LoadCampaign(data_dir, flags);
  std::string policy = options.policy;
  if (!options.policy_command.empty()) {
    config.external_policies.push_back(CommandPolicy(options));
    policy = "external";
  }
  if (options.trial >= config.trials) {
    throw campaign::UsageError("--trial " + std::to_string(options.trial) + ": the campaign has " +
                               std::to_string(config.trials) + " trials (0.." +
                               std::to_string(config.trials - 1) + ")");
  }
  CheckCampaignPolicy(policy, config);
  if (!options.json.empty()) campaign::CheckOutputFile(options.json);
  const ShippedKnowledge shipped = LoadShippedKnowledge(data_dir);
  const recovery::OutcomeModels models = CampaignOutcomeModels(
      shipped, config,
      options.outcome_model.empty() ? "campaign.outcome_model" : "--outcome-model");
  Watchers watch(options);
  const campaign::CampaignTrial trial =
      campaign::RunCampaignTrial(config, options.trial, policy, data_dir.string(),
                                 shipped.knowledge, &models, watch.observers, watch.hook);
  if (watch.video) watch.video->Finish();
  if (trial.run) std::cout << FormatPolicyRun(*trial.run);
  const std::string line = trial.record.dump() + "\n";
  if (options.json.empty()) {
    std::cout << line;
  } else {
    campaign::WriteOutputFile(options.json, line);
    if (options.json != campaign::kStdout) std::cout << "wrote " << options.json << "\n";
  }
  if (watch.video) {
    std::cout << "wrote " << options.video << " (" << watch.video->frames() << " frames)\n";
  }
  return trial.record["success"].get<bool>() ? kExitOk : kExitNotAchieved;
}

int RunPlan(const GlobalOptions& global, const RunOptions& options) {
  if (!options.config.empty()) return RunCampaignTrialCommand(global, options);
  if (options.plan.empty())
    throw campaign::UsageError("run: give --plan NAME (or --config FILE --trial K)");
  if (!options.json.empty()) campaign::CheckOutputFile(options.json);
  if (options.policy_command.empty()) CheckRegisteredPolicy(options.policy);
  const auto data_dir = campaign::FindDataDir(global.data_dir);
  std::optional<core::Knowledge> knowledge = LoadKnowledge(data_dir, options);
  if (!knowledge) return kExitBadInput;

  sim::TrialConfig config;
  config.scene = campaign::ResolveDataFile(
                     data_dir, options.scene.empty() ? DefaultScene(options) : options.scene)
                     .string();
  config.plan = options.plan;
  config.args = options.args;
  config.seed = options.seed;
  // the seed draws the background errors of a real arm: small servo errors at every MOVETO
  // and potentiometer offsets, well below the actions' tolerances (as in the scenarios)
  config.arm_errors.servo_probability = 1.0;
  config.arm_errors.servo_sigma = {0.0004, 0.0004, 0.0004, 0.001, 0.001, 0.001};
  config.arm_errors.pot_sigma = {0.0002, 0.0002, 0.0002, 0.0005, 0.0005, 0.0005, 0.0002, 0.0002};

  Watchers watch(options);
  // the outcome models are checked against --kb, so only policies that use them load them
  std::optional<recovery::OutcomeModels> models;
  if (recovery::UsesOutcomeModels(options.policy) || !options.policy_command.empty()) {
    models = campaign::LoadOutcomeModels(data_dir.string(), *knowledge);
    if (!models) return kExitBadInput;
    if (!options.outcome_model.empty()) {
      models =
          WithOutcomeModelFile(*models, options.outcome_model, "", *knowledge, "--outcome-model");
    }
  }
  recovery::PolicyOptions policy_options;
  policy_options.fra.max_patches = options.budget;
  if (models) policy_options.outcome_models = &*models;
  std::optional<campaign::PolicyRun> ran;
  if (options.policy_command.empty()) {
    ran = campaign::RunWithPolicy(config, *knowledge, options.policy, policy_options,
                                  watch.observers, watch.hook);
  } else {
    const campaign::ExternalPolicySpec spec = CommandPolicy(options);
    try {
      ran = campaign::RunWithHandler(
          config, *knowledge, spec.name,
          [&] {
            return campaign::MakeExternalHandler(spec, "", *knowledge, policy_options, 0,
                                                 options.seed);
          },
          watch.observers, watch.hook);
    } catch (const campaign::PolicyFault& fault) {
      std::cerr << "mend run: " << fault.what()
                << "\nstatus: " << (fault.timeout() ? "policy_timeout" : "policy_error") << "\n";
      return kExitNotAchieved;
    }
  }
  const campaign::PolicyRun& run = *ran;
  const sim::TrialResult& result = run.result;
  if (watch.video) watch.video->Finish();
  if (result.run.status == core::RunStatus::kBadInput) {
    for (const core::Diagnostic& d : result.run.diagnostics) {
      std::cerr << "mend run: error: " << d.message << "\n";
    }
    return kExitBadInput;
  }
  std::cout << FormatPolicyRun(run);
  if (!options.json.empty()) {
    campaign::WriteOutputFile(options.json, campaign::PolicyRunToJson(config, run).dump(2) + "\n");
    if (options.json != campaign::kStdout) std::cout << "wrote " << options.json << "\n";
  }
  if (watch.video) {
    std::cout << "wrote " << options.video << " (" << watch.video->frames() << " frames)\n";
  }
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
      "Failures go to the recovery policy (--policy): none aborts at the first failure; retry "
      "repeats the failed action (at most twice each); replan discards the failed action's "
      "beliefs, runs LOCATE again and re-enters the plan at the latest step whose kernel "
      "holds (the baselines of thesis 1.3, no failure analysis); fra "
      "(the default) runs failure reason analysis and the PLAN-PATCHER; moa runs multiple "
      "outcome analysis (core/knowledge/outcomes/*.kb) and the identified outcome's recovery; "
      "mend runs FRA and lets DECIDER send COMPLEX reasons to MOA (thesis 5.5); moa-bayes and "
      "mend-bayes are moa and mend with the probabilistic MOA (issue 21: a posterior from a "
      "learned model's READINGS, an anomaly below its ANOMALY-THRESHOLD).\n"
      "Exit codes: 0 task achieved, 3 aborted / human aid needed, 2 bad input, 1 internal.");
  command->add_option("--plan", options->plan, "Plan (or action) to run, e.g. PICKUP");
  command->add_option("--config", options->config,
                      "Campaign config: run its trial --trial K under --policy and print the "
                      "record the campaign writes for it (a replay; --seed overrides the "
                      "campaign seed)");
  command->add_option("--trial", options->trial, "With --config: the trial to run (0-based)")
      ->transform(IntegerIn(0, std::numeric_limits<int>::max()));
  command->add_option("--args", options->args, "Constant arguments, e.g. ROCK1 STATION1");
  command->add_option("--plan-file", options->plan_files, "Extra .plan files (repeatable)")
      ->check(CLI::ExistingFile);
  command->add_option("--kb", options->kb, "Knowledge base instead of core/knowledge/actions.kb")
      ->check(CLI::ExistingFile);
  command->add_option("--scene", options->scene,
                      "MJCF scene (default: mjcf/collect.xml for plans with a station, else "
                      "mjcf/pickup.xml)");
  CLI::Option* seed = AddSeedOption(
      command, &options->seed,
      "Seed of the trial's background errors (small servo errors, potentiometer offsets)");
  command->add_flag("--trace", options->trace,
                    "Print the flow of control and data between MEND and the operative modules");
  command->add_option("--json", options->json,
                      "Write the final trace and status as JSON (- for stdout; a link is written "
                      "through to its file)");
  command->add_option("--video", options->video,
                      "Record the trial from the overview camera (.avi, MJPG)");
  command
      ->add_option(
          "--policy", options->policy,
          "Recovery policy: " + RegisteredPoliciesHelp() +
              "; with --config also oracle, the upper bound told the truth (scoring only), and "
              "the config's [policies.NAME]")
      ->capture_default_str();
  command->add_option("--outcome-model", options->outcome_model,
                      "An outcome-model file (e.g. written by `mend learn`) whose models replace "
                      "the shipped ones of their actions (with --config: instead of the "
                      "config's campaign.outcome_model)");
  command->add_option("--policy-command", options->policy_command,
                      "Run the failures by an external policy instead: a program that speaks "
                      "tools/campaign/external/protocol.md on stdin/stdout, e.g. \"python3 "
                      "python/examples/retry.py\" (split at spaces, run in this folder; named "
                      "'external')");
  command
      ->add_option("--decision-timeout", options->decision_timeout_s,
                   "With --policy-command: the longest wait for any one reply (s)")
      ->check(CLI::Range(0.001, 3600.0))
      ->capture_default_str();
  command->add_option("--budget", options->budget, "Recovery patches allowed per trial")
      ->transform(IntegerIn(0, 100))
      ->capture_default_str();
  command->callback([=] {
    options->seed_given = seed->count() > 0;
    *exit_code = RunPlan(*global, *options);
  });
}

}  // namespace mend::tools
