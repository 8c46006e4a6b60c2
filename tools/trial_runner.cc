#include "tools/trial_runner.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "recovery/failure_tree_dot.h"
#include "recovery/outcome_model_parser.h"
#include "sim/task_score.h"
#include "tools/atomic_file.h"
#include "tools/data_dir.h"
#include "tools/recovery_json.h"
#include "tools/recovery_text.h"
#include "tools/trace_json.h"
#include "tools/trace_text.h"

namespace mend::tools {

recovery::Policy PolicyFromFlag(const std::string& name) {
  if (auto policy = recovery::ParsePolicy(name)) return *policy;
  std::string known;
  for (const std::string& p : recovery::PolicyNames()) known += (known.empty() ? "" : ", ") + p;
  throw UsageError("--policy " + name + ": unknown policy; expected one of " + known);
}

std::optional<recovery::OutcomeModels> LoadOutcomeModels(const std::string& data_dir,
                                                         const core::Knowledge& knowledge) {
  core::Parsed<recovery::OutcomeModels> models =
      recovery::LoadOutcomeModelFiles(recovery::DefaultOutcomeModelFiles(data_dir), knowledge);
  for (const core::Diagnostic& d : models.diagnostics) std::cerr << FormatDiagnostic(d) << "\n";
  if (!models.ok()) return std::nullopt;
  return std::move(*models.value);
}

PolicyRun RunWithPolicy(const sim::TrialConfig& config, const core::Knowledge& knowledge,
                        recovery::Policy policy, const recovery::PolicyOptions& options,
                        const std::vector<core::ExecutiveObserver*>& observers,
                        const sim::StepHook& step_hook) {
  std::unique_ptr<recovery::RecordingRecoveryHandler> handler =
      recovery::MakeRecoveryHandler(policy, options);
  sim::OutcomeTruth truth(*handler,
                          config.args.empty() ? std::string() : sim::BodyName(config.args[0]));
  std::vector<core::ExecutiveObserver*> all = observers;
  all.push_back(&truth);
  PolicyRun run;
  run.policy = policy;
  run.result = sim::RunTrial(config, knowledge, truth, all, step_hook, truth.Ready());
  run.episodes = handler->episodes();
  run.true_outcomes = truth.outcomes();
  run.status = recovery::StatusOf(run.result.run, run.episodes);
  return run;
}

std::string FormatPolicyRun(const PolicyRun& run) {
  const sim::TrialResult& result = run.result;
  std::string text;
  for (const recovery::RecoveryEpisode& episode : run.episodes) text += FormatEpisode(episode);
  text += FormatTrace(result.trace);
  text += result.run.report + "\n";
  char line[200];
  std::snprintf(line, sizeof line,
                "status: %s (policy %s; %d primitives, %d nodes, %.1f s simulated)\n",
                std::string(recovery::TrialStatusName(run.status)).c_str(),
                std::string(recovery::PolicyName(run.policy)).c_str(), result.run.primitives_sent,
                result.run.nodes_executed, result.simulated_seconds);
  text += line;
  for (const recovery::RecoveryEpisode& episode : run.episodes) {
    if (!episode.outcome) continue;
    if (const sim::TrueOutcome* truth =
            sim::FindTrueOutcome(run.true_outcomes, episode.failed_node)) {
      text +=
          "true outcome at " + episode.failed_label + " (scoring only): " + truth->label.outcome +
          " (" + truth->label.description + "); MOA identified " +
          (episode.outcome->identified.empty() ? "nothing" : episode.outcome->identified) + "\n";
    }
  }
  if (!result.fault.empty()) text += "simulation fault: " + result.fault + "\n";
  if (result.score.scored) {
    text += "ground truth (scoring only): " + result.score.goal + ": " +
            (result.score.success ? "yes" : "no") + " (" + result.score.verdict + ")\n";
  }
  return text;
}

nlohmann::json PolicyRunToJson(const sim::TrialConfig& config, const PolicyRun& run) {
  nlohmann::json record = TrialToJson(config, run.result);
  record["mend_status"] = record["status"];
  record["policy"] = std::string(recovery::PolicyName(run.policy));
  record["status"] = std::string(recovery::TrialStatusName(run.status));
  AddRecoverySummary(run.episodes, &record);
  record["true_outcome"] = nullptr;
  record["true_outcome_description"] = nullptr;
  for (const recovery::RecoveryEpisode& episode : run.episodes) {
    if (!episode.outcome) continue;
    if (const sim::TrueOutcome* truth =
            sim::FindTrueOutcome(run.true_outcomes, episode.failed_node)) {
      record["true_outcome"] = truth->label.outcome;
      record["true_outcome_description"] = truth->label.description;
    }
    break;  // the first analysis, as identified_outcome
  }
  return record;
}

std::vector<std::string> WriteFailureTreeDot(const PolicyRun& run, const std::string& path) {
  if (run.episodes.empty()) {
    throw UsageError("--dot " + path + ": nothing failed, so there is no failure tree to draw");
  }
  const recovery::RecoveryEpisode& last = run.episodes.back();
  WriteFileAtomically(path,
                      recovery::FailureTreeToDot(last.tree, last.chosen ? &*last.chosen : nullptr));
  std::vector<std::string> written{path};
  if (std::system("command -v dot >/dev/null 2>&1") == 0) {
    const std::string svg = std::filesystem::path(path).replace_extension(".svg").string();
    const std::string temp = svg + ".tmp";
    const std::string command = "dot -Tsvg '" + path + "' -o '" + temp + "' 2>/dev/null";
    if (std::system(command.c_str()) == 0 && std::rename(temp.c_str(), svg.c_str()) == 0) {
      written.push_back(svg);
    } else {
      std::remove(temp.c_str());
    }
  }
  return written;
}

}  // namespace mend::tools
