#include "tools/cli/cmd_learn.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/actions/outcome_probes.h"
#include "core/suggest.h"
#include "recovery/outcome_model_parser.h"
#include "tools/campaign/discovery/outcome_discovery.h"
#include "tools/campaign/discovery/outcome_discovery_tables.h"
#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/io/data_dir.h"
#include "tools/campaign/learning/anomaly_calibration.h"
#include "tools/campaign/learning/named_states.h"
#include "tools/campaign/learning/outcome_learning.h"
#include "tools/campaign/runner/indexed_runner.h"
#include "tools/campaign/trial/policy_run.h"
#include "tools/cli/campaign_setup.h"
#include "tools/cli/global_options.h"
#include "tools/cli/option_checks.h"

namespace mend::tools {
namespace {

// The action whose model is learned: the one discovery samples errors for.
constexpr const char* kAction = "MOVE-HAND-TO-GRASP";
// The training seeds when --seeds is not given. 5 and 11 tuned the shipped model, 23 and 29
// are held out for reporting (tools/campaign/learning/README.md).
constexpr const char* kTrainingSeeds = "101-104";
// Progress lines on stderr, every this many trials of a seed (and at its end).
constexpr int kProgressEvery = 50;

struct LearnOptions {
  std::string config;  // empty: bench/campaigns/discover-mhtg.toml
  std::string seeds = kTrainingSeeds;
  int trials = 500;
  int jobs = 0;
  std::string out;
  std::string probe;  // a probe (core/actions/outcome_probes.h) and the named states to add
};

// "101-104" or "5,11" or "5,101-104": the seeds in order, each once. Throws UsageError.
std::vector<uint64_t> SeedsOrThrow(const std::string& text) {
  auto bad = [&](const std::string& why) {
    return campaign::UsageError("--seeds " + text + ": " + why +
                                " (expected seeds and ranges, e.g. 101-104 or 5,11)");
  };
  auto number = [&](const std::string& digits) -> uint64_t {
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
        digits.size() > 18) {
      throw bad("'" + digits + "' is not a seed");
    }
    return std::stoull(digits);
  };
  std::vector<uint64_t> seeds;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(start, end - start);
    const std::size_t dash = item.find('-');
    const uint64_t first = number(item.substr(0, dash));
    const uint64_t last = dash == std::string::npos ? first : number(item.substr(dash + 1));
    if (last < first) throw bad("the range " + item + " runs backwards");
    if (last - first >= 1000) throw bad("the range " + item + " has more than 1000 seeds");
    for (uint64_t s = first; s <= last; ++s) {
      for (const uint64_t seen : seeds) {
        if (seen == s) throw bad("seed " + std::to_string(s) + " is given twice");
      }
      seeds.push_back(s);
    }
    start = end + 1;
  }
  return seeds;
}

std::string SeedList(const std::vector<uint64_t>& seeds) {
  std::string text;
  for (const uint64_t s : seeds) text += (text.empty() ? "" : ", ") + std::to_string(s);
  return text;
}

int RunLearn(const GlobalOptions& global, const LearnOptions& options) {
  const std::vector<uint64_t> seeds = SeedsOrThrow(options.seeds);
  if (std::filesystem::is_directory(options.out)) {
    throw campaign::UsageError("--out " + options.out + ": is a directory; name the .kb file");
  }
  const auto data_dir = campaign::FindDataDir(global.data_dir);
  const ShippedKnowledge shipped = LoadShippedKnowledge(data_dir);
  const recovery::OutcomeModel* shipped_model = shipped.models.Find(kAction);
  if (shipped_model == nullptr) {
    throw campaign::UsageError(std::string("no outcome model of ") + kAction);
  }
  if (!options.probe.empty() && !core::ParseProbe(options.probe)) {
    throw campaign::UsageError("--probe " + options.probe + ": no probe" +
                               core::DidYouMean(options.probe, core::ProbeFamily()) +
                               " (e.g. ALONG-PROBE-5; core/actions/outcome_probes.h)");
  }
  // with a probe: the model discovery reads and learning fits has it, and the named states
  const std::vector<campaign::NamedState> named =
      options.probe.empty() ? std::vector<campaign::NamedState>{} : campaign::NamedStates();
  const recovery::OutcomeModel extended =
      campaign::WithNamedStates(*shipped_model, options.probe, named);
  const recovery::OutcomeModel* model = &extended;

  CampaignFlags flags;
  flags.config =
      options.config.empty()
          ? campaign::ResolveDataFile(data_dir, "bench/campaigns/discover-mhtg.toml").string()
          : options.config;
  flags.trials = options.trials;
  std::cout << "mend learn: " << kAction << " (" << model->name << "), seeds " << SeedList(seeds)
            << ", " << options.trials << " trials each" << std::endl;
  std::vector<campaign::DiscoveryTables> runs;
  std::vector<campaign::CalibrationFailure> catalogued;  // for the anomaly thresholds
  double probe_seconds = 0;
  int probe_runs = 0;
  for (const uint64_t seed : seeds) {
    flags.seed = seed;
    campaign::DiscoveryOptions run;
    run.config = LoadCampaign(data_dir, flags);
    run.jobs = campaign::ClampJobs(options.jobs, options.trials);
    run.data_dir = data_dir.string();
    run.snapshots = false;
    const auto started = std::chrono::steady_clock::now();
    run.progress = [&](int done, int total) {
      if (done % kProgressEvery != 0 && done != total) return;
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      std::fprintf(stderr, "learn: seed %llu: %d/%d trials (%.1f trials/s)\n",
                   static_cast<unsigned long long>(seed), done, total, s > 0 ? done / s : 0.0);
    };
    campaign::DiscoveryCampaign campaign = campaign::RunDiscovery(run, shipped.knowledge, *model);
    campaign::NameStates(named, &campaign.records);
    if (!options.probe.empty()) {
      probe_seconds += campaign::MeanSeconds(campaign.records, options.probe);
      ++probe_runs;
    }
    runs.push_back(campaign::TabulateDiscovery(campaign.records, *model));
    for (const campaign::DiscoveryRecord& record : campaign.records) {
      const campaign::DiscoveryObservation& seen = record.observation;
      const int outcome = model->OutcomeIndex(seen.label.outcome);
      if (record.kind == "action-failed" && seen.labelled && outcome >= 0) {
        catalogued.push_back({outcome, seen.tests});
      }
    }
  }
  campaign::LearnedModel learned = campaign::LearnOutcomeModel(*model, runs);
  // the probe's cost: its robot time, the mean over the seeds of its mean simulated seconds
  const double probe_cost =
      probe_runs == 0 ? 0 : std::max(1.0, std::round(probe_seconds / probe_runs));
  for (recovery::OutcomeTest& test : learned.model.tests) {
    if (test.name == options.probe) test.cost = probe_cost;
  }
  const campaign::AnomalyCalibration calibration =
      campaign::CalibrateAnomalyThresholds(learned.model, catalogued);
  learned.model.anomaly_thresholds = campaign::Thresholds(calibration);

  std::string counts;
  for (std::size_t o = 0; o < learned.model.outcomes.size(); ++o) {
    counts += (o == 0 ? "" : ", ") + learned.model.outcomes[o] + " " +
              std::to_string(learned.outcome_counts[o]);
  }
  std::vector<std::string> header = {
      "Outcome model " + model->name + " of " + kAction + ", learned from physics by:",
      "  mend learn --config " + std::filesystem::path(flags.config).filename().string() +
          " --seeds " + options.seeds + " --trials " + std::to_string(options.trials) +
          (options.probe.empty() ? "" : " --probe " + options.probe),
      "Outcome discovery on seeds " + SeedList(seeds) + " (" + std::to_string(options.trials) +
          " trials each): " + std::to_string(learned.failures) + " failures of the action,",
      "labelled " + counts + ".",
      "Each entry from the Jeffreys Beta posterior of its test reading true in its outcome: 1",
      "when the 95% credible interval's lower bound is at least 0.9, -1 when its upper bound is",
      "at most 0.1, else 0. Costs, ACQUIRE-WHEN rules and recoveries are the shipped model's.",
      "READINGS, FREQUENCIES and ANOMALY-THRESHOLDS are for the probabilistic MOA (policies",
      "moa-bayes and mend-bayes); the thesis's MOA reads only the entries.",
  };
  for (const campaign::NamedState& state : named) {
    header.push_back("Added by --probe " + options.probe + ": the test " + options.probe +
                     " (cost " + std::to_string(static_cast<int>(probe_cost)) +
                     ": its mean simulated seconds) and the outcome " + state.outcome + ",");
    header.push_back("the uncatalogued training failures \"" + state.kind + "\" (thesis " +
                     state.thesis + "), with RECOVERY HUMAN-AID.");
  }
  const std::string text =
      campaign::LearnedModelText(learned, header, campaign::CalibrationNotes(calibration));
  // what is written must load as the shipped model does (`mend check` accepts it)
  const auto loaded = recovery::LoadOutcomeModelTexts({{options.out, text}}, shipped.knowledge);
  if (!loaded.ok()) {
    throw std::runtime_error("internal error: the learned model does not load back");
  }
  campaign::WriteFileAtomically(options.out, text);

  const std::vector<std::string> diff = campaign::LearnedDiff(learned);
  std::cout << "entries that differ from the shipped model: " << diff.size() << "\n";
  for (const std::string& line : diff) std::cout << "  " << line << "\n";
  std::vector<std::string> tests;
  std::vector<std::vector<int>> entries;
  for (const recovery::OutcomeTest& test : learned.model.tests) {
    tests.push_back(test.name);
    entries.push_back(test.entries);
  }
  const campaign::MinimumTests minimum =
      campaign::MinimumTestsOf(tests, learned.model.outcomes, entries);
  std::cout << "the learned matrix "
            << (minimum.sufficient ? "separates every pair of outcomes" : "leaves unseparated:");
  for (const auto& [a, b] : minimum.unseparated) std::cout << " " << a << "/" << b;
  std::cout << "\n";
  for (const std::string& line : campaign::CalibrationNotes(calibration)) std::cout << line << "\n";
  std::cout << "wrote " << options.out << " (check it: mend tests-min " << options.out << ")\n";
  return kExitOk;
}

}  // namespace

void AddLearnCommand(CLI::App* app, const GlobalOptions* global, int* exit_code) {
  auto options = std::make_shared<LearnOptions>();
  CLI::App* command = app->add_subcommand(
      "learn",
      "Fit MOVE-HAND-TO-GRASP's outcome model to physics: run outcome discovery (as `mend "
      "discover`) on each training seed, pool how often each test of the model read true in "
      "each labelled outcome, and give each entry by the credible interval of its Jeffreys Beta "
      "posterior (1 when the 95% interval's lower bound is at least 0.9, -1 when its upper bound "
      "is at most 0.1, else 0). Writes FILE.kb in the format of "
      "core/knowledge/outcomes/move_hand_to_grasp.kb, each row with its counts, costs, "
      "ACQUIRE-WHEN rules and recoveries kept from the shipped model, and for the probabilistic "
      "MOA (policies moa-bayes, mend-bayes) the counts as READINGS and FREQUENCIES and "
      "ANOMALY-THRESHOLDS calibrated on the catalogued training failures (split conformal per "
      "outcome: at most 5% of each outcome's failures below its threshold); prints the entries "
      "that differ from it. Deterministic for the "
      "seeds and trials, whatever --jobs. Progress on "
      "stderr. Exits 0 when written, 2 on bad input.");
  command->add_option("--config", options->config,
                      "The worlds' distributions (a campaign config; default "
                      "bench/campaigns/discover-mhtg.toml; its trials and seed are replaced)");
  command->add_option("--seeds", options->seeds, "Training seeds, e.g. 101-104 or 5,11")
      ->capture_default_str();
  command->add_option("--trials", options->trials, "Trials per seed")
      ->transform(IntegerIn(1, campaign::kMaxTrials))
      ->capture_default_str();
  AddJobsOption(command, &options->jobs, "each with its own world and GL context");
  command->add_option("--out", options->out, "The model file to write (FILE.kb)")->required();
  command->add_option(
      "--probe", options->probe,
      "Also add this probe (core/actions/outcome_probes.h; the one `mend discover --probes "
      "family` finds to separate best, e.g. ALONG-PROBE-5) as an ACQUIRE test, read in every "
      "training failure, its cost its mean simulated seconds; and name the thesis's Fig 5.8 "
      "(one finger on a rock longer than the open hand, uncatalogued) as outcome "
      "LONG-ONE-TOUCH with RECOVERY HUMAN-AID, learned from those training failures");
  command->callback([=] { *exit_code = RunLearn(*global, *options); });
}

}  // namespace mend::tools
