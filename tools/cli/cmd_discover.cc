#include "tools/cli/cmd_discover.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "core/actions/outcome_probes.h"
#include "core/knowledge_loader.h"
#include "core/suggest.h"
#include "render/image_io.h"
#include "tools/campaign/discovery/discovery_report.h"
#include "tools/campaign/discovery/outcome_discovery.h"
#include "tools/campaign/discovery/outcome_discovery_tables.h"
#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/io/data_dir.h"
#include "tools/campaign/runner/indexed_runner.h"
#include "tools/campaign/runner/provenance.h"
#include "tools/campaign/trial/policy_run.h"
#include "tools/cli/campaign_setup.h"
#include "tools/cli/global_options.h"
#include "tools/cli/option_checks.h"

namespace mend::tools {
namespace {

// The actions discovery can sample errors for: the CLI name and the action.
const std::vector<std::pair<std::string, std::string>> kActions = {
    {"move-hand-to-grasp", "MOVE-HAND-TO-GRASP"}};

// Progress lines on stderr, every this many trials (and at the end).
constexpr int kProgressEvery = 10;

struct DiscoverOptions {
  std::string action;
  int trials = 0;
  uint64_t seed = 1;
  std::string config;  // empty: bench/campaigns/discover-mhtg.toml
  int jobs = 0;        // 0: not given, the hardware threads
  std::string out;
  std::string policy = "moa";   // "mend": also run the whole FRA, DECIDER, MOA chain
  std::string outcome_model;    // a file whose model of the action replaces the shipped one
  std::string probes = "none";  // "none", "family" or NAME,NAME,...
};

// The probes of --probes: none, the whole family, or members of it named (with did-you-mean).
std::vector<std::string> ProbesOrThrow(const std::string& text) {
  if (text == "none") return {};
  const std::vector<std::string> family = core::ProbeFamily();
  if (text == "family") return family;
  std::vector<std::string> probes;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const std::string name = text.substr(start, end - start);
    if (!core::ParseProbe(name)) {
      throw campaign::UsageError(
          "--probes: '" + name + "' is no probe" + core::DidYouMean(name, family) +
          " (none, family, or members such as ALONG-PROBE+6, ACROSS-PROBE+10, TOUCH-PROBE+20: "
          "a signed offset in mm, core/actions/outcome_probes.h)");
    }
    if (std::find(probes.begin(), probes.end(), name) == probes.end()) probes.push_back(name);
    start = end + 1;
  }
  return probes;
}

std::string ActionOrThrow(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::vector<std::string> names;
  for (const auto& [cli, action] : kActions) {
    if (lower == cli) return action;
    names.push_back(cli);
  }
  std::string all;
  for (const std::string& n : names) all += (all.empty() ? "" : ", ") + n;
  throw campaign::UsageError("--action " + name + ": unknown action" +
                             core::DidYouMean(lower, names) + " (discovery knows: " + all + ")");
}

// The output directory (checked with CheckOutputDir before anything else), created if
// missing.
std::filesystem::path OutputDirOrThrow(const std::string& out) {
  namespace fs = std::filesystem;
  const fs::path dir(out);
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) {
    throw campaign::UsageError("--out " + out + ": cannot create the directory" +
                               (error ? ": " + error.message() : std::string()));
  }
  return dir;
}

// The command line as given (from /proc/self/cmdline), shell-quoted where needed.
std::string CommandLine(const DiscoverOptions& o) {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.empty()) {
    return "mend discover --action " + o.action + " --trials " + std::to_string(o.trials) +
           " --seed " + std::to_string(o.seed) + " --out " + o.out;
  }
  std::string line;
  std::size_t start = 0;
  for (bool first = true; start < text.size(); first = false) {
    std::size_t end = text.find('\0', start);
    if (end == std::string::npos) end = text.size();
    std::string arg = text.substr(start, end - start);
    if (first) arg = std::filesystem::path(arg).filename().string();
    const bool plain = !arg.empty() && arg.find_first_not_of(
                                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                           "0123456789-_./=:+,@") == std::string::npos;
    line += (line.empty() ? "" : " ") + (plain ? arg : "'" + arg + "'");
    start = end + 1;
  }
  return line;
}

void PrintTotals(const campaign::DiscoveryTables& t, const std::filesystem::path& dir) {
  std::cout << "frequencies:";
  for (const auto& [label, count] : t.frequencies) std::cout << " " << label << " " << count << ";";
  std::cout << "\ncontradictions of the shipped matrix: " << t.contradictions.size() << "\n";
  for (const campaign::Contradiction& c : t.contradictions) {
    std::printf("  %s on %s: model %d, read true in %.3f of %d\n", c.test.c_str(),
                c.outcome.c_str(), c.model, c.empirical_fraction, c.n);
  }
  std::printf(
      "moa_accuracy: %d/%d = %.3f (catalogued outcomes; the right recovery: %d/%d = %.3f)\n",
      t.moa_correct, t.moa_cases, t.moa_accuracy(), t.moa_same_recovery, t.moa_cases,
      t.moa_recovery_accuracy());
  std::printf(
      "moa_accuracy_all: %d/%d = %.3f (every failure; uncatalogued right when reported as an "
      "anomaly)\n",
      t.all_correct, t.all_cases, t.moa_accuracy_all());
  std::printf("anomaly_recall: %d/%d = %.3f (%d by MOA, %d by the recovery that followed)\n",
              t.anomaly_reported, t.uncatalogued_cases, t.anomaly_recall(),
              t.anomaly_reported_by_moa, t.anomaly_reported_by_recovery);
  if (t.chain_cases > 0) {
    std::printf(
        "chain_accuracy: %d/%d = %.3f (FRA, DECIDER, MOA; reached MOA in %d; %d uncatalogued "
        "reported as anomalies)\n",
        t.chain_correct, t.chain_cases, t.chain_accuracy(), t.chain_reached_moa,
        t.chain_anomalies_reported);
  }
  std::cout << "wrote " << (dir / "discovery.json").string() << " and "
            << (dir / "summary.md").string() << "\n";
}

int RunDiscover(const GlobalOptions& global, const DiscoverOptions& options) {
  const std::string action = ActionOrThrow(options.action);
  const std::vector<std::string> probes = ProbesOrThrow(options.probes);
  campaign::CheckOutputDir("--out", options.out);
  const auto data_dir = campaign::FindDataDir(global.data_dir);
  const ShippedKnowledge shipped = LoadShippedKnowledge(data_dir);
  const core::Knowledge* knowledge = &shipped.knowledge;
  const recovery::OutcomeModels given =
      options.outcome_model.empty() ? shipped.models
                                    : WithOutcomeModelFile(shipped.models, options.outcome_model,
                                                           action, *knowledge, "--outcome-model");
  const recovery::OutcomeModels* models = &given;
  const recovery::OutcomeModel* model = models->Find(action);
  if (model == nullptr) throw campaign::UsageError("no outcome model of " + action + " is shipped");

  CampaignFlags flags;
  flags.config =
      options.config.empty()
          ? campaign::ResolveDataFile(data_dir, "bench/campaigns/discover-mhtg.toml").string()
          : options.config;
  flags.trials = options.trials;
  flags.seed = options.seed;
  campaign::DiscoveryOptions run;
  run.config = LoadCampaign(data_dir, flags);
  const std::filesystem::path dir = OutputDirOrThrow(options.out);
  run.jobs = campaign::ClampJobs(options.jobs, options.trials);
  run.data_dir = data_dir.string();
  run.probes = probes;
  if (options.policy == "mend" || options.policy == "mend-bayes") run.chain = models;
  if (options.policy == "moa-bayes" || options.policy == "mend-bayes") {
    run.bayes = recovery::BayesOptions{};
  }
  const auto started = std::chrono::steady_clock::now();
  run.progress = [&](int done, int total) {
    if (done % kProgressEvery != 0 && done != total) return;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::fprintf(stderr, "discover: %d/%d trials (%.1f trials/s)\n", done, total,
                 s > 0 ? done / s : 0.0);
  };
  std::cout << "mend discover: " << action << " (" << model->name
            << (options.outcome_model.empty() ? "" : " of " + options.outcome_model) << "), "
            << options.trials << " trials, seed " << options.seed << ", " << run.jobs
            << " worker thread(s)" << std::endl;
  const campaign::DiscoveryCampaign campaign = campaign::RunDiscovery(run, *knowledge, *model);
  const campaign::DiscoveryTables tables = campaign::TabulateDiscovery(campaign.records, *model);

  campaign::DiscoveryReportInfo info{action,
                                     model->name,
                                     options.trials,
                                     options.seed,
                                     CommandLine(options),
                                     campaign::DiscoveryDistributions(run.config),
                                     {},
                                     campaign::CampaignProvenance(run.config, data_dir.string()),
                                     campaign::ClusterUncatalogued(campaign.records, *model)};
  // a rerun replaces the last run's snapshots: discover owns DIR/snapshots/
  std::error_code error;
  std::filesystem::remove_all(dir / "snapshots", error);
  for (const auto& [kind, snapshot] : campaign.snapshots) {
    info.snapshots[kind] = campaign::SnapshotPath(kind);
    std::filesystem::create_directories(dir / "snapshots", error);
    if (error)
      throw campaign::UsageError("cannot create " + (dir / "snapshots").string() + ": " +
                                 error.message());
    render::WritePngAtomic(dir / campaign::SnapshotPath(kind), snapshot.image);
  }
  campaign::WriteFileAtomically((dir / "discovery.json").string(),
                                campaign::DiscoveryJson(info, campaign, tables).dump(2) + "\n");
  campaign::WriteFileAtomically((dir / "summary.md").string(),
                                campaign::DiscoverySummaryMarkdown(info, tables));
  PrintTotals(tables, dir);
  return kExitOk;
}

}  // namespace

void AddDiscoverCommand(CLI::App* app, const GlobalOptions* global, int* exit_code) {
  auto options = std::make_shared<DiscoverOptions>();
  CLI::App* command = app->add_subcommand(
      "discover",
      "Outcome discovery: run the action N times in physics (scene mjcf/pickup.xml, plan "
      "PICKUP) under sampled servo, location, camera calibration and rock-size errors; at its "
      "first failure label what really happened (ground truth), read every test of its outcome "
      "model in that state, run MEND's multiple outcome analysis, and end the trial. Writes "
      "DIR/discovery.json (frequencies, the empirical and derived test matrices, contradictions "
      "of the shipped model, uncatalogued states, the confusion matrix, moa_accuracy, the "
      "minimum test set of the derived matrix, one record per trial), DIR/summary.md and one "
      "overview snapshot per kind of uncatalogued state in DIR/snapshots/ (a rerun into the same "
      "DIR replaces these files and empties DIR/snapshots/ first). Trial i depends only "
      "on (seed, i): the JSON is the same for any --jobs. Progress on stderr. Exits 0 when the "
      "campaign ran, 2 on bad input.");
  command->add_option("--action", options->action, "The action: move-hand-to-grasp")->required();
  command->add_option("--trials", options->trials, "Number of trials")
      ->transform(IntegerIn(1, campaign::kMaxTrials))
      ->required();
  AddSeedOption(command, &options->seed, "Seed of the campaign");
  command->add_option("--config", options->config,
                      "The worlds' distributions (a campaign config; default "
                      "bench/campaigns/discover-mhtg.toml; its trials and seed are replaced by "
                      "--trials and --seed)");
  AddJobsOption(command, &options->jobs, "each with its own world and GL context");
  command->add_option("--out", options->out, "Output directory (created if missing)")->required();
  command
      ->add_option("--policy", options->policy,
                   "moa: run multiple outcome analysis directly on each failure; mend: also "
                   "run MEND's whole chain (FRA, DECIDER, then MOA) from the same state and "
                   "report its accuracy (chain_accuracy); moa-bayes and mend-bayes: the same "
                   "with the probabilistic MOA (a posterior from the model's READINGS and "
                   "FREQUENCIES, an anomaly below its ANOMALY-THRESHOLD)")
      ->check(CLI::IsMember({"moa", "mend", "moa-bayes", "mend-bayes"}))
      ->capture_default_str();
  command->add_option("--outcome-model", options->outcome_model,
                      "An outcome-model file (e.g. written by `mend learn`) whose model of the "
                      "action replaces the shipped one, for MOA and the chain alike");
  command
      ->add_option("--probes", options->probes,
                   "Also read these information-gathering probes from each failure state, after "
                   "the model's tests, and report how well each separates every kind of "
                   "uncatalogued state from the outcome MEND took it for (summary.md, \"What "
                   "separates them\"): none, family (ALONG-PROBE-9, -7, -6, -5, -4, -3, -2, -1, "
                   "+2, ACROSS-PROBE+0 and "
                   "+10, TOUCH-PROBE+0, +20, +40), or a comma-separated list of members")
      ->capture_default_str();
  command->callback([=] { *exit_code = RunDiscover(*global, *options); });
}

}  // namespace mend::tools
