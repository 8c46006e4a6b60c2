#include "tools/cli/cmd_falsify.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <tuple>

#include "tools/campaign/falsify/falsify_run.h"
#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/io/data_dir.h"
#include "tools/campaign/io/usage_error.h"
#include "tools/campaign/runner/indexed_runner.h"
#include "tools/cli/campaign_setup.h"
#include "tools/cli/cmd_campaign.h"
#include "tools/cli/global_options.h"
#include "tools/cli/option_checks.h"
#include "tools/cli/policy_run_text.h"

namespace mend::tools {
namespace {

using campaign::UsageError;

std::atomic<bool> g_interrupted{false};

extern "C" void OnFalsifyInterrupt(int) {
  g_interrupted = true;
}

struct FalsifyOptions {
  CampaignFlags flags;
  campaign::FalsifySettings settings;
  std::string out = "falsify";
  int jobs = 0;
  bool resume = false;
  bool no_pictures = false;
  int replay = -1;
  std::string shard;  // I/N: a shard task
  int shards = 0;     // N: the coordinator of sharded iterations
};

// The options that decide a search's trials: --resume takes them from the directory.
const std::vector<std::string> kSearchOptions = {
    "--config",     "--policy",    "--budget",
    "--method",     "--seed",      "--include-constraints",
    "--ce-samples", "--elite",     "--smoothing",
    "--correlated", "--particles", "--kill",
    "--steps",      "--rho"};

void PrintEnd(const nlohmann::json& modes, const std::string& out) {
  const nlohmann::json& e = modes.at("estimate");
  std::printf("%d trials, %d failures (%d excluded as constraints), %d counterexamples\n",
              modes.at("trials").get<int>(), modes.at("failures").get<int>(),
              modes.at("constraint_failures_excluded").get<int>(),
              modes.at("counterexamples").get<int>());
  std::printf("P(counterexample) under the nominal distribution: %.3g [%.3g, %.3g]%s\n",
              e.at("p").get<double>(), e.at("lo").get<double>(), e.at("hi").get<double>(),
              e.at("trusted").get<bool>() ? "" : " (not trusted)");
  if (!e.at("warning").get<std::string>().empty()) {
    std::printf("  warning: %s\n", e.at("warning").get<std::string>().c_str());
  }
  std::printf("%zu modes:\n", modes.at("modes").size());
  for (const nlohmann::json& mode : modes.at("modes")) {
    const nlohmann::json& s = mode.at("signature");
    const nlohmann::json& p = mode.at("probability");
    std::printf("  %-8s %3d trials  p %.3g [%.3g, %.3g]  %s %s  replay: %s\n",
                mode.at("id").get<std::string>().c_str(), mode.at("size").get<int>(),
                p.at("p").get<double>(), p.at("lo").get<double>(), p.at("hi").get<double>(),
                s.at("action").get<std::string>().c_str(),
                s.at("trigger").get<std::string>().c_str(),
                mode.at("representative").at("replay").get<std::string>().c_str());
  }
  std::cout << "wrote " << out << "/falsify.jsonl, " << out << "/modes.json and " << out
            << "/report.html\n";
}

int Replay(const GlobalOptions& global, const FalsifyOptions& options) {
  const auto data_dir = campaign::FindDataDir(global.data_dir);
  const campaign::CampaignConfig config = campaign::FalsifyConfig(options.out);
  const campaign::FalsifySettings settings = campaign::ReadFalsifySettings(options.out);
  const std::string policy =
      options.settings.policy.empty() ? settings.policy : options.settings.policy;
  CheckCampaignPolicy(policy, config);
  const ShippedKnowledge shipped = LoadShippedKnowledge(data_dir);
  const recovery::OutcomeModels models = CampaignOutcomeModels(shipped, config);
  const campaign::FalsifyReplay replay = campaign::ReplayFalsifyTrial(
      config, options.out, options.replay, policy, data_dir.string(), shipped.knowledge, &models);
  const nlohmann::json& record = replay.record;
  std::cout << record.dump() << "\n";
  if (policy == settings.policy) {
    const bool same = replay.recorded == record;
    std::cerr << "falsify: the replay " << (same ? "equals" : "DIFFERS FROM") << " trial "
              << options.replay << " of " << options.out << "/falsify.jsonl\n";
    if (!same) return kExitInternal;
  }
  return record.at("success").get<bool>() ? kExitOk : kExitNotAchieved;
}

// What a shard task or a waiting coordinator did, on stdout; its exit code.
int PrintShardResult(const campaign::FalsifyResult& result, const FalsifyOptions& options,
                     int shards) {
  if (!options.shard.empty()) {
    if (result.shard_file.empty()) {
      std::printf("the search in %s has all its %d trials: no shard to run\n", options.out.c_str(),
                  result.trials);
    } else {
      std::printf("%s %s (%d trials)\n", result.shard_existed ? "already written:" : "wrote",
                  result.shard_file.c_str(), result.shard_trials);
    }
    return kExitOk;
  }
  std::string missing;
  for (int s : result.missing_shards) missing += " " + std::to_string(s);
  std::printf(
      "waiting: iteration %d (after trial %d) needs its shards%s of %d: run `mend falsify --out "
      "%s --shard I/%d` for each, then this command again\n",
      *result.waiting, result.trials, missing.c_str(), shards, options.out.c_str(), shards);
  return kExitWaiting;
}

int Falsify(const GlobalOptions& global, const FalsifyOptions& options, const CLI::App& command) {
  if (options.replay >= 0) {
    if (!options.shard.empty() || options.shards > 0) {
      throw UsageError("--replay reruns one recorded trial: drop --shard and --shards");
    }
    return Replay(global, options);
  }
  const auto data_dir = campaign::FindDataDir(global.data_dir);
  campaign::CampaignConfig config;
  campaign::FalsifySettings settings = options.settings;
  int shard = -1, shards = options.shards;
  if (!options.shard.empty()) {
    std::tie(shard, shards) = ParseShard(options.shard);
    if (options.shards > 0) {
      throw UsageError("--shard " + options.shard + " is a task of a sharded search; --shards " +
                       std::to_string(options.shards) + " its coordinator: give one");
    }
    if (!settings.compare.empty()) {
      throw UsageError(
          "--compare with --shard: the coordinator (--shards N) replays the "
          "counterexamples at the end");
    }
  }
  if (options.resume || shard >= 0) {
    const std::string why =
        shard >= 0 ? "--shard runs a part of the search in " : "--resume continues the search in ";
    for (const std::string& name : kSearchOptions) {
      if (command.count(name) > 0) {
        throw UsageError(why + options.out +
                         " with its own settings (falsify.json, config.toml): drop " + name);
      }
    }
    config = campaign::FalsifyConfig(options.out);
    const std::string compare = settings.compare;
    settings = campaign::ReadFalsifySettings(options.out);
    if (!compare.empty()) settings.compare = compare;
  } else {
    CampaignFlags flags = options.flags;
    flags.seed = settings.search.seed;
    config = LoadCampaign(data_dir, flags);
    if (config.sweep) {
      throw UsageError(config.path +
                       ": [sweep] gives trial k a listed value, not a draw of a "
                       "distribution; falsify searches distributions: remove the sweep");
    }
    if (settings.policy.empty()) settings.policy = "mend";
  }
  CheckCampaignPolicy(settings.policy, config);
  if (!settings.compare.empty()) {
    CheckCampaignPolicy(settings.compare, config, "--compare " + settings.compare + ": ");
    if (settings.compare == settings.policy) {
      throw UsageError("--compare " + settings.compare + ": the search's own policy");
    }
  }
  const ShippedKnowledge shipped = LoadShippedKnowledge(data_dir);
  const recovery::OutcomeModels models = CampaignOutcomeModels(shipped, config);
  campaign::FalsifyRunOptions run;
  run.out_dir = options.out;
  run.data_dir = data_dir.string();
  run.jobs = campaign::ClampJobs(options.jobs, settings.search.budget);
  run.resume = options.resume;
  run.shard = shard;
  run.shards = shards;
  run.pictures = !options.no_pictures;
  run.stop = &g_interrupted;
  run.replay_command = "mend falsify --out " + options.out;
  const auto started = std::chrono::steady_clock::now();
  double last = -10;
  run.progress = [&](const campaign::FalsifyProgress& p) {
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (s - last < 5 && p.done != p.budget) return;
    last = s;
    std::fprintf(stderr, "falsify: %d/%d trials, iteration %d, %d counterexamples (%.1f s)\n",
                 p.done, p.budget, p.iteration, p.counterexamples, s);
  };
  std::cerr << "falsify: " << config.path << ", " << settings.search.method << " under "
            << settings.policy << ", budget " << settings.search.budget << ", seed "
            << settings.search.seed << ", " << run.jobs << " worker thread(s)"
            << (options.resume ? ", resuming" : "")
            << (shard >= 0
                    ? ", shard " + options.shard
                    : (shards > 0 ? ", coordinating " + std::to_string(shards) + " shards" : ""))
            << "\n";
  std::signal(SIGINT, OnFalsifyInterrupt);
  const campaign::FalsifyResult result =
      campaign::RunFalsify(config, settings, run, shipped.knowledge, &models);
  std::signal(SIGINT, SIG_DFL);
  if (result.interrupted) {
    if (shard >= 0) {
      std::cerr << "falsify: interrupted: shard " << options.shard
                << " wrote nothing; run it again\n";
    } else {
      std::cerr << "falsify: interrupted after " << result.trials
                << " trials (whole iterations kept); continue with --resume --out " << options.out
                << "\n";
    }
    return kExitInterrupted;
  }
  if (shard >= 0 || result.waiting) return PrintShardResult(result, options, shards);
  PrintEnd(result.modes, options.out);
  return kExitOk;
}

}  // namespace

void AddFalsifyCommand(CLI::App* app, const GlobalOptions* global, int* exit_code) {
  auto options = std::make_shared<FalsifyOptions>();
  options->settings.policy.clear();  // unset: mend, or the search's own for --replay
  CLI::App* command = app->add_subcommand(
      "falsify",
      "Search for the worlds where recovery fails: a search over the config's distributions "
      "(never outside their support) for counterexamples, the trials whose task really failed "
      "(a score below 0: tools/campaign/falsify/trial_score.h), without those whose first "
      "failure only a person can clear (a constraint) unless --include-constraints.\n"
      "Methods: mc (plain Monte Carlo), ce (the cross-entropy method, an importance-sampling "
      "estimate with its effective sample size), ams (adaptive multilevel splitting, an "
      "estimate with a confidence interval). Writes DIR/falsify.jsonl (every trial: iteration, "
      "latent world, score, weight, record), DIR/iterations.jsonl, DIR/modes.json (the "
      "counterexamples clustered into failure modes, each with its region, nominal "
      "probability, representative trial, replay command, snapshots and failure tree), "
      "DIR/report.html and, with --compare, DIR/compare.jsonl. The same seed and settings give "
      "the same files for any --jobs.\n"
      "Examples:\n"
      "  mend falsify --policy mend --budget 600 --method ce --seed 1 --out f\n"
      "  mend falsify --method ams --compare retry --out f2\n"
      "  mend falsify --out f --replay 417         trial 417 again: its record, exactly\n"
      "  mend falsify --resume --out f             continue after a kill\n"
      "Sharded (each iteration a job array; tools/slurm/falsify.sh runs this loop):\n"
      "  mend falsify --method ce --out f --shards 4     the coordinator: exit 75, waiting\n"
      "  mend falsify --out f --shard 0/4   (... 3/4)   the next iteration's trials k % 4 == I\n"
      "  mend falsify --resume --out f --shards 4        joins them; again until exit 0\n"
      "Exit codes: 0 done, 2 bad input, 75 waiting for shards (--shards), 130 interrupted "
      "(SIGINT: the running iteration's trials finish and are dropped; continue with --resume), "
      "1 internal (a replay that differs).");
  command->add_option("--config", options->flags.config,
                      "Campaign config whose distributions are the nominal worlds (default "
                      "bench/campaigns/standard.toml); its trials and policies are not used");
  command->add_option("--policy", options->settings.policy,
                      "The policy searched (default mend; with --replay, the search's)");
  command->add_option("--budget", options->settings.search.budget, "Trials in all")
      ->transform(IntegerIn(1, campaign::kMaxTrials))
      ->capture_default_str();
  command->add_option("--method", options->settings.search.method, "mc, ce or ams")
      ->check(CLI::IsMember(campaign::SearchMethods()))
      ->capture_default_str();
  AddSeedOption(command, &options->settings.search.seed,
                "Seed of the search and of its trials' physics");
  command->add_option("--out", options->out, "Output directory")->capture_default_str();
  AddJobsOption(command, &options->jobs, "each with its own world and GL context");
  command->add_flag("--resume", options->resume,
                    "Continue the search in --out (its own settings) after a kill");
  command->add_option("--shard", options->shard,
                      "Run one shard I/N of the search in --out: the trials k % N == I of the "
                      "first iteration falsify.jsonl lacks, into DIR/shards/ITER/I-of-N.jsonl "
                      "(the directory's settings, as --resume; no lock: tasks run at once)");
  command
      ->add_option("--shards", options->shards,
                   "Coordinate a search whose iterations run as N shards: join each "
                   "iteration's shard files into falsify.jsonl; exit 75 at the first that "
                   "lacks one, 0 at the end")
      ->transform(IntegerIn(1, 1 << 20));
  command->add_flag("--include-constraints", options->settings.include_constraints,
                    "Count failures whose first failure is a constraint (only a person can "
                    "clear it: a rock too wide, too heavy, wedged) as counterexamples");
  command->add_option("--compare", options->settings.compare,
                      "Replay every trial of the search under this policy too, paired: the "
                      "modes where it succeeds, and its own failures where --policy succeeds");
  command->add_flag("--no-pictures", options->no_pictures,
                    "Skip each mode's snapshots and failure tree (and the replay check)");
  command
      ->add_option("--replay", options->replay,
                   "Replay trial K of the search in --out (under --policy, default the "
                   "search's) and print its record")
      ->transform(IntegerIn(0, campaign::kMaxTrials));
  command
      ->add_option("--ce-samples", options->settings.search.ce_samples, "ce: trials per iteration")
      ->transform(IntegerIn(2, campaign::kMaxTrials))
      ->capture_default_str();
  command->add_option("--elite", options->settings.search.elite, "ce: the elite fraction")
      ->transform(NumberIn(0.001, 1))
      ->capture_default_str();
  command
      ->add_option("--smoothing", options->settings.search.fit.smoothing,
                   "ce: the weight of each new fit against the previous distribution")
      ->transform(NumberIn(0.01, 1))
      ->capture_default_str();
  command->add_flag("--correlated", options->settings.search.fit.correlated,
                    "ce: fit correlations between keys too (a full covariance, shrunk toward "
                    "the diagonal)");
  command->add_option("--particles", options->settings.search.particles, "ams: particles")
      ->transform(IntegerIn(2, 100000))
      ->capture_default_str();
  command
      ->add_option("--kill", options->settings.search.kill,
                   "ams: the fraction of particles killed per level")
      ->transform(NumberIn(0.001, 0.999))
      ->capture_default_str();
  command
      ->add_option("--steps", options->settings.search.steps,
                   "ams: MCMC steps per killed particle and level")
      ->transform(IntegerIn(1, 1000))
      ->capture_default_str();
  command
      ->add_option("--rho", options->settings.search.rho,
                   "ams: the correlation of a preconditioned Crank-Nicolson step")
      ->transform(NumberIn(0, 0.999))
      ->capture_default_str();
  command->callback([=] { *exit_code = Falsify(*global, *options, *command); });
}

}  // namespace mend::tools
