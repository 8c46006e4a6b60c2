#include "tools/campaign/trial/oracle_recovery_handler.h"

#include <algorithm>
#include <utility>

#include "recovery/decider.h"
#include "recovery/failure_tree_builder.h"
#include "recovery/moa_recovery_handler.h"
#include "recovery/plan_patcher.h"
#include "tools/campaign/trial/true_causes.h"

namespace mend::campaign {
namespace {

// FRA's explanations with the first whose leaf is a true cause chosen (FRA's own choice when
// none is: then the thesis's rules are the limit).
recovery::ExplanationChoice TrueChoice(recovery::ExplanationChoice fra, const OracleTruth& truth) {
  std::vector<recovery::Explanation> all;
  if (fra.chosen) all.push_back(*fra.chosen);
  all.insert(all.end(), fra.alternatives.begin(), fra.alternatives.end());
  const auto true_one = std::find_if(all.begin(), all.end(), [&](const auto& explanation) {
    return std::count(truth.causes.begin(), truth.causes.end(), CauseKey(explanation)) > 0;
  });
  if (true_one == all.end() || true_one == all.begin()) return fra;
  recovery::ExplanationChoice choice;
  choice.chosen = *true_one;
  for (auto it = all.begin(); it != all.end(); ++it) {
    if (it != true_one) choice.alternatives.push_back(*it);
  }
  return choice;
}

bool IsTrue(const recovery::ExplanationChoice& choice, const OracleTruth& truth) {
  return choice.chosen &&
         std::count(truth.causes.begin(), truth.causes.end(), CauseKey(*choice.chosen)) > 0;
}

// The reading the true outcome gives `test` in `model`: its matrix entry, where it has one.
core::TestReading TrueReading(const recovery::OutcomeModel& model, const std::string& outcome,
                              std::string_view test, core::TestReading reading) {
  const int o = model.OutcomeIndex(outcome);
  const int t = model.TestIndex(test);
  if (o < 0 || t < 0) return reading;
  const int entry = model.tests[t].entries[o];
  if (entry == 0) return reading;
  return core::TestReading::Read(entry > 0, "oracle: " + outcome + " (measured: " +
                                                (reading.status == core::TestReading::Status::kRead
                                                     ? std::string(reading.value ? "true" : "false")
                                                     : "no reading") +
                                                ")");
}

}  // namespace

core::RecoveryDecision OracleRecoveryHandler::Recover(core::RecoveryContext& context) {
  recovery::RecoveryEpisode episode = StartEpisode(context);
  const OracleTruth truth = truth_(context);
  // FRA's tree and choice when its choice is true; else a true explanation of the tree that
  // keeps every reason the manifestation pruned (PESV cannot see a vertical servo error)
  episode.tree = recovery::BuildFailureTree(recovery::AnalysisInputOf(context));
  recovery::ExplanationChoice choice = recovery::ChooseExplanation(episode.tree);
  if (!IsTrue(choice, truth)) {
    recovery::FailureAnalysisInput all = recovery::AnalysisInputOf(context);
    all.prune_by_manifestation = false;
    recovery::FailureTree tree = recovery::BuildFailureTree(all);
    recovery::ExplanationChoice unpruned = TrueChoice(recovery::ChooseExplanation(tree), truth);
    if (IsTrue(unpruned, truth)) {
      episode.tree = std::move(tree);
      choice = std::move(unpruned);
    }
  }
  episode.chosen = std::move(choice.chosen);
  episode.alternatives = std::move(choice.alternatives);
  const std::string prefix = "ORACLE (ground truth, an upper bound): ";
  if (!episode.chosen) {
    episode.why = "no explanation";
    return budget().Decide(context, recovery::PatchPlan{}, prefix, std::move(episode));
  }
  const recovery::PatchPlan fra_patch =
      recovery::PatchFor(episode.tree, *episode.chosen, context.knowledge);
  episode.why = fra_patch.why;
  const core::DeciderClass decider =
      recovery::ClassOf(episode.tree, *episode.chosen, context.knowledge.kb);
  episode.decider = std::string(core::DeciderClassName(decider));
  const std::string decided = prefix + "explanation " + recovery::ToString(*episode.chosen) + ". ";
  const core::TraceNode* node = context.trace.Find(context.failed_node);
  const recovery::OutcomeModel* model =
      models_ == nullptr || node == nullptr || decider == core::DeciderClass::kSimple
          ? nullptr
          : models_->Find(node->call.action,
                          recovery::FailedActionReason(episode.tree, *episode.chosen));
  if (model == nullptr) return budget().Decide(context, fra_patch, decided, std::move(episode));
  // a true outcome the model does not have (the labeller's "uncatalogued", or none) cannot be
  // told to MOA in the model's terms: MOA answers from its own tests, as under mend
  const bool catalogued = model->OutcomeIndex(truth.outcome) >= 0;
  episode.outcome = recovery::RunOutcomeAnalysis(
      *model, context, [&](std::string_view test, core::TestReading reading) {
        return catalogued ? TrueReading(*model, truth.outcome, test, std::move(reading)) : reading;
      });
  const std::string summary = decided + recovery::MoaSummary(*episode.outcome);
  // as under mend: an identified outcome's recovery; an anomaly aborts; an ambiguity falls back
  // on the PLAN-PATCHER's patch for the explanation
  switch (episode.outcome->result) {
    case recovery::OutcomeAnalysis::Result::kIdentified: {
      const recovery::PatchPlan patch = recovery::OutcomePatch(*episode.outcome, context.knowledge);
      episode.why = patch.why;
      return budget().Decide(context, patch, summary, std::move(episode));
    }
    case recovery::OutcomeAnalysis::Result::kAnomaly:
      episode.why = "MOA: " + episode.outcome->why + ": recovery planning aborted";
      return budget().Decide(context, recovery::PatchPlan{}, summary, std::move(episode));
    case recovery::OutcomeAnalysis::Result::kAmbiguous:
      break;
  }
  episode.why =
      "MOA: " + episode.outcome->why + "; the PLAN-PATCHER's patch instead (" + fra_patch.why + ")";
  return budget().Decide(context, fra_patch, summary, std::move(episode));
}

}  // namespace mend::campaign
