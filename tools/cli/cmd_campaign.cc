#include "tools/cli/cmd_campaign.h"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>

#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/io/data_dir.h"
#include "tools/campaign/report/report.h"
#include "tools/campaign/runner/campaign_dir.h"
#include "tools/campaign/runner/campaign_files.h"
#include "tools/campaign/runner/campaign_finish.h"
#include "tools/campaign/runner/campaign_runner.h"
#include "tools/campaign/runner/indexed_runner.h"
#include "tools/campaign/summary/campaign_summary.h"
#include "tools/cli/campaign_progress.h"
#include "tools/cli/campaign_setup.h"
#include "tools/cli/option_checks.h"
#include "tools/cli/policy_run_text.h"

namespace mend::tools {
namespace {

using campaign::UsageError;

std::atomic<bool> g_interrupted{false};

extern "C" void OnInterrupt(int) {
  g_interrupted = true;
}

struct CampaignOptions {
  CampaignFlags flags;
  int jobs = 0;
  std::string shard;
  bool resume = false;
  std::string out = "campaign";
  std::vector<std::string> merge;
  bool allow_partial = false;
  bool no_pictures = false;
  std::vector<std::string> given;  // the flags given on the command line
};

// The flags that choose what to run, which --merge takes from its shards.
constexpr const char* kRunFlags[] = {"--config", "--trials", "--seed",         "--policy",
                                     "--shard",  "--resume", "--outcome-model"};

void PrintEnd(const nlohmann::json& summary, const std::string& dir) {
  if (summary.contains("incomplete")) {
    std::cout << "INCOMPLETE: " << summary["incomplete"]["records"] << " of "
              << summary["incomplete"]["expected"]
              << " records; every figure below is of the records there are\n";
  }
  std::cout << campaign::SummaryTable(summary);
  std::cout << "wrote " << dir << "/results.jsonl, " << dir << "/summary.json\n";
  std::cout << "report: " << dir << "/report.html\n";
}

int Merge(const std::filesystem::path& data_dir, const CampaignOptions& options) {
  for (const char* flag : kRunFlags) {
    if (std::find(options.given.begin(), options.given.end(), flag) != options.given.end()) {
      throw UsageError(std::string(flag) +
                       " with --merge: a merge takes the campaign from its shards' config.toml; "
                       "give --merge, --out, --allow-partial, --jobs and --no-pictures only");
    }
  }
  const ShippedKnowledge shipped = LoadShippedKnowledge(data_dir);
  const auto claim = campaign::ClaimCampaignDir("--out", options.out, campaign::Claim::kCreate);
  const campaign::MergeResult merged =
      campaign::MergeShards(options.merge, options.out, data_dir.string(), options.allow_partial);
  claim->Keep();
  std::vector<campaign::ConfigError> errors;
  auto config =
      campaign::ParseCampaignConfig(merged.config_text, options.out + "/config.toml", &errors);
  if (!config) throw UsageError(options.out + "/config.toml: does not parse");
  const recovery::OutcomeModels models = CampaignOutcomeModels(shipped, *config);
  const nlohmann::json summary = campaign::FinishCampaign(
      *config,
      {options.out, data_dir.string(), options.jobs, !options.no_pictures, merged.expected},
      shipped.knowledge, &models);
  PrintEnd(summary, options.out);
  return kExitOk;
}

int RunCampaignCommand(const GlobalOptions& global, const CampaignOptions& options) {
  const auto data_dir = campaign::FindDataDir(global.data_dir);
  campaign::CheckOutputDir("--out", options.out);
  if (!options.merge.empty()) return Merge(data_dir, options);
  if (options.allow_partial) throw UsageError("--allow-partial: only with --merge");
  campaign::CampaignConfig config = LoadCampaign(data_dir, options.flags);
  const auto [shard_index, shard_count] =
      options.shard.empty() ? std::pair<int, int>{0, 1} : ParseShard(options.shard);
  const ShippedKnowledge shipped = LoadShippedKnowledge(data_dir);
  const recovery::OutcomeModels models = CampaignOutcomeModels(
      shipped, config,
      options.flags.outcome_model.empty() ? "campaign.outcome_model" : "--outcome-model");
  const int items = static_cast<int>(config.policies.size()) *
                    ((config.trials - shard_index + shard_count - 1) / shard_count);
  campaign::CampaignRunOptions run;
  run.out_dir = options.out;
  run.data_dir = data_dir.string();
  run.jobs = campaign::ClampJobs(options.jobs ? options.jobs : config.jobs, items);
  run.shard_index = shard_index;
  run.shard_count = shard_count;
  run.resume = options.resume;
  run.stop = &g_interrupted;
  const auto claim = campaign::ClaimCampaignDir(
      "--out", options.out, options.resume ? campaign::Claim::kExisting : campaign::Claim::kCreate);
  ProgressPrinter printer;
  run.progress = [&](const campaign::CampaignProgress& p) { printer.Update(p); };
  // the banner once the directory is accepted, so that a refused one gets its error line only
  run.started = [&](int workers) {
    claim->Keep();
    std::cerr << "campaign: " << config.path << ", " << config.trials << " trials, seed "
              << config.seed << ", policies";
    for (const std::string& p : config.policies) std::cerr << " " << p;
    if (run.shard_count > 1) std::cerr << ", shard " << options.shard;
    std::cerr << ", " << workers << " worker thread(s)\n";
  };
  std::signal(SIGINT, OnInterrupt);
  const campaign::CampaignRunResult result =
      campaign::RunCampaign(config, run, shipped.knowledge, &models);
  std::signal(SIGINT, SIG_DFL);
  printer.Finish();
  const nlohmann::json summary =
      campaign::FinishCampaign(config,
                               {options.out, data_dir.string(), run.jobs,
                                !options.no_pictures && !result.interrupted, result.total},
                               shipped.knowledge, &models);
  PrintEnd(summary, options.out);
  if (result.interrupted) {
    std::cerr << "campaign: interrupted after " << result.written << " new records; continue with "
              << "--resume\n";
    return kExitInterrupted;
  }
  return kExitOk;
}

}  // namespace

void AddCampaignCommand(CLI::App* app, const GlobalOptions* global, int* exit_code) {
  auto options = std::make_shared<CampaignOptions>();
  CLI::App* command = app->add_subcommand(
      "campaign",
      "Run a Monte-Carlo campaign: every policy on the same sampled worlds, scored against "
      "ground truth.\n"
      "Trial k draws its world from the config's distributions and seed k of --seed; every "
      "policy meets that world. Writes DIR/results.jsonl (one record per trial and policy, in "
      "that order), DIR/timing.jsonl (wall times), DIR/summary.json, DIR/trees/, "
      "DIR/snapshots/ and DIR/report.html, and prints the summary table.\n"
      "Examples:\n"
      "  mend campaign --out campaign                       the standard campaign\n"
      "  mend campaign --trials 40 --policy none,mend --seed 7 --jobs 2 --out c\n"
      "  mend campaign --shard 0/4 --out c/shard-0          one of four shards (Slurm: "
      "tools/slurm/)\n"
      "  mend campaign --merge c/shard-0 c/shard-1 c/shard-2 c/shard-3 --out c\n"
      "  mend campaign --resume --out c                     continue after a kill\n"
      "Exit codes: 0 done, 2 bad input, 130 interrupted (SIGINT: running trials finish, the "
      "summary is written; continue with --resume), 1 internal.");
  command->add_option("--config", options->flags.config,
                      "Campaign config (TOML; default bench/campaigns/standard.toml; format: "
                      "bench/campaigns/README.md)");
  command->add_option("--trials", options->flags.trials, "Trials (overrides the config)")
      ->transform(IntegerIn(1, campaign::kMaxTrials));
  command->add_option("--seed", options->flags.seed, "Campaign seed (overrides the config)")
      ->transform(IntegerIn(0, kMaxSeed));
  command->add_option(
      "--policy", options->flags.policies,
      "Policies, comma-separated (overrides the config): " + RegisteredPoliciesHelp() +
          "; oracle (the upper bound, told the truth: scoring only); and the "
          "config's external policies, [policies.NAME] "
          "(tools/campaign/external/protocol.md)");
  command->add_option("--outcome-model", options->flags.outcome_model,
                      "An outcome-model file (e.g. written by `mend learn`) whose models replace "
                      "the shipped ones of their actions (overrides the config's "
                      "campaign.outcome_model)");
  AddJobsOption(command, &options->jobs, "each with its own world and GL context",
                "the config's jobs, or the hardware threads when it says 0");
  command->add_option("--shard", options->shard, "Run only trials k with k % N == I (I/N)");
  command->add_flag("--resume", options->resume,
                    "Continue the campaign in --out (refused for another config)");
  command->add_option("--out", options->out, "Output directory")->capture_default_str();
  command
      ->add_option("--merge", options->merge,
                   "Join these shard directories into --out: every (trial, policy) of the "
                   "campaign exactly once, checked")
      ->expected(1, -1);
  command->add_flag("--allow-partial", options->allow_partial,
                    "With --merge: join shards that miss records or whole shards (a deliberate "
                    "partial merge; summary.json says \"incomplete\")");
  command->add_flag("--no-pictures", options->no_pictures,
                    "Skip the failure trees and outcome snapshots (faster)");
  command->callback([=] {
    for (const CLI::Option* option : command->get_options()) {
      if (option->count() > 0) options->given.push_back(option->get_name());
    }
    *exit_code = RunCampaignCommand(*global, *options);
  });
}

void AddReportCommand(CLI::App* app, const GlobalOptions*, int* exit_code) {
  auto dir = std::make_shared<std::string>();
  CLI::App* command = app->add_subcommand(
      "report",
      "Write DIR/report.html from a campaign directory (summary.json, results.jsonl, trees/, "
      "snapshots/): self-contained HTML with inline SVG charts.\n"
      "Example: mend report campaign");
  command->add_option("DIR", *dir, "Campaign directory")->required();
  command->callback([=] {
    const auto claim = campaign::ClaimCampaignDir("report", *dir, campaign::Claim::kLockOnly);
    std::string error;
    if (!campaign::WriteReport(*dir, &error)) throw UsageError(error);
    std::cout << "report: " << *dir << "/report.html\n";
    *exit_code = kExitOk;
  });
}

}  // namespace mend::tools
