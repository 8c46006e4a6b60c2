#include "recovery/moa_recovery_handler.h"

#include "recovery/plan_patcher.h"

namespace mend::recovery {
namespace {

// The failed action's MOA-ROUTINE, reading feedback and acquiring through the executive.
class RoutineTestReader : public OutcomeTestReader {
 public:
  RoutineTestReader(const core::ActionRoutines& routines, const core::MoaInput& input,
                    core::RecoveryContext& context, const ReadingFilter& filter)
      : routines_(routines), input_(input), context_(context), filter_(filter) {}

  core::TestReading Feedback(std::string_view test) override {
    return Filtered(test, routines_.ReadFeedbackTest(test, input_, context_.world));
  }
  core::TestReading Acquire(std::string_view test) override {
    return Filtered(test,
                    routines_.RunInformationTest(test, input_, context_.gatherer, &context_.world));
  }

 private:
  core::TestReading Filtered(std::string_view test, core::TestReading reading) const {
    return filter_ ? filter_(test, std::move(reading)) : reading;
  }

  const core::ActionRoutines& routines_;
  const core::MoaInput& input_;
  core::RecoveryContext& context_;
  const ReadingFilter& filter_;
};

}  // namespace

OutcomeAnalysis RunOutcomeAnalysis(const OutcomeModel& model, core::RecoveryContext& context,
                                   const ReadingFilter& filter,
                                   const std::optional<BayesOptions>& bayes) {
  const core::TraceNode* node = context.trace.Find(context.failed_node);
  const core::ActionRoutines* routines =
      node == nullptr ? nullptr : context.actions.Find(node->call.action);
  if (routines == nullptr) {
    OutcomeAnalysis analysis;
    analysis.model = model.name;
    analysis.why = "no routines for the failed action";
    return analysis;
  }
  const std::string frame = "FAILURE-HAND-" + std::to_string(context.failed_node);
  const core::HandFrame failure_hand = context.world.hand().frame;
  context.world.AddFrame({frame, failure_hand});
  const core::MoaInput input{node->call,
                             context.replies,
                             failure_hand,
                             context.failure,
                             /*from_failure_hand=*/bayes.has_value(),
                             context.world.hand().finger_separation};
  RoutineTestReader reader(*routines, input, context, filter);
  if (bayes) return AnalyseOutcomesBayes(model, reader, node->call.args, frame, *bayes);
  return AnalyseOutcomes(model, reader, node->call.args, frame);
}

PatchPlan OutcomePatch(const OutcomeAnalysis& analysis, const core::Knowledge& knowledge) {
  PatchPlan plan;
  if (analysis.result != OutcomeAnalysis::Result::kIdentified) {
    plan.why = "MOA: " + analysis.why;
    return plan;
  }
  if (analysis.human_aid) {
    plan.why = "outcome " + analysis.identified +
               " identified, whose recovery is HUMAN-AID: a state MEND knows it cannot recover";
    return plan;
  }
  plan.steps = analysis.recovery;
  if (!ExpandSteps(knowledge, &plan)) return plan;
  plan.ok = true;
  plan.why = plan.steps.empty() ? "recovery of " + analysis.identified + ": nothing more"
                                : "recovery of " + analysis.identified;
  return plan;
}

std::string MoaSummary(const OutcomeAnalysis& analysis) {
  return "MOA (" + analysis.model + "): " + DescribeTests(analysis) + "; " + analysis.why + ". ";
}

core::RecoveryDecision MoaRecoveryHandler::Recover(core::RecoveryContext& context) {
  RecoveryEpisode episode = StartEpisode(context);
  const core::TraceNode* node = context.trace.Find(context.failed_node);
  const OutcomeModel* model = node == nullptr ? nullptr : models_.Find(node->call.action);
  if (model == nullptr) {
    episode.why = "no outcome model for " + (node ? node->call.action : std::string("the action"));
    return budget().Decide(context, PatchPlan{}, "MOA: ", std::move(episode));
  }
  episode.outcome = RunOutcomeAnalysis(*model, context, {}, bayes_);
  const PatchPlan patch = OutcomePatch(*episode.outcome, context.knowledge);
  episode.why = patch.why;
  return budget().Decide(context, patch, MoaSummary(*episode.outcome), std::move(episode));
}

}  // namespace mend::recovery
