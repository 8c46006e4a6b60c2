#include "tools/cli/policy_run_text.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "recovery/failure_tree_dot.h"
#include "tools/campaign/atomic_file.h"
#include "tools/campaign/data_dir.h"
#include "tools/cli/recovery_text.h"
#include "tools/cli/trace_text.h"

namespace mend::tools {

using campaign::PolicyRun;
using campaign::UsageError;
using campaign::WriteFileAtomically;

recovery::Policy PolicyFromFlag(const std::string& name) {
  if (auto policy = recovery::ParsePolicy(name)) return *policy;
  std::string known;
  for (const std::string& p : recovery::PolicyNames()) known += (known.empty() ? "" : ", ") + p;
  throw UsageError("--policy " + name + ": unknown policy; expected one of " + known);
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
