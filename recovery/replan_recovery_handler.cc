#include "recovery/replan_recovery_handler.h"

#include <algorithm>

namespace mend::recovery {
namespace {

std::string Joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : "; ") + item;
  return text;
}

// RESULT, FINDS and PROVIDES of `call`, instantiated: what it supplies to the steps after it.
std::vector<core::Proposition> EffectsOf(const core::KnowledgeBase& kb,
                                         const core::ActionCall& call) {
  std::vector<core::Proposition> effects;
  const core::ActionModel* model = kb.FindAction(call.action);
  if (model == nullptr) return effects;
  const core::Bindings bindings = model->Bind(call.args);
  for (const auto* list : {&model->results, &model->finds, &model->provides}) {
    for (const core::Proposition& effect : *list) {
      effects.push_back(core::Substitute(effect, bindings));
    }
  }
  return effects;
}

bool Supplied(const std::vector<core::Proposition>& supplied, const core::Proposition& what) {
  return std::any_of(supplied.begin(), supplied.end(),
                     [&](const core::Proposition& s) { return core::Matches(s, what); });
}

// The arguments of `call` its INITIATE checks as objects.
std::vector<std::string> ObjectsOf(const core::ActionLibrary& actions,
                                   const core::ActionCall& call) {
  std::vector<std::string> objects;
  const core::ActionRoutines* routines = actions.Find(call.action);
  if (routines == nullptr) return objects;
  const std::vector<core::ParamKind>& kinds = routines->param_kinds();
  for (std::size_t i = 0; i < kinds.size() && i < call.args.size(); ++i) {
    if (kinds[i] == core::ParamKind::kObject) objects.push_back(call.args[i]);
  }
  return objects;
}

// The objects to LOCATE again: the failed action's, or the plan's when it names none.
std::vector<std::string> ObjectsToRelocate(const core::ActionLibrary& actions,
                                           const core::ActionCall& failed,
                                           const std::vector<PlanStep>& plan) {
  std::vector<std::string> objects = ObjectsOf(actions, failed);
  if (!objects.empty()) return objects;
  for (const PlanStep& step : plan) {
    for (const std::string& object : ObjectsOf(actions, step.call)) {
      if (std::find(objects.begin(), objects.end(), object) == objects.end()) {
        objects.push_back(object);
      }
    }
  }
  return objects;
}

// Why `check` (of `call`) does not hold for the kernel, or nothing.
std::optional<std::string> CheckViolation(const core::ConditionCheck& check,
                                          const core::ActionCall& call, bool discarded) {
  const core::Verdict verdict = check.judgement.verdict;
  if (verdict != core::Verdict::kFalse && (!discarded || verdict == core::Verdict::kTrue)) {
    return std::nullopt;
  }
  return std::string(core::FailureKindName(check.condition.kind)) + " " +
         core::ToString(check.condition.what) + " of " + core::ToString(call) + " is " +
         std::string(core::VerdictName(verdict)) +
         (discarded ? " (discarded, not re-verified)" : "") + " (" + check.judgement.why + ")";
}

// The patch that re-enters at `plan[first]`: the locate steps (less one the plan step itself
// is), then the plan from there; the kernel's verdict on it.
struct Candidate {
  std::vector<core::ActionCall> calls;
  std::optional<std::string> violation;
};

Candidate Reenter(const core::RecoveryContext& context, const core::WorldModel& believed,
                  const Replanning& replanning, const std::vector<PlanStep>& plan,
                  std::size_t first) {
  Candidate candidate;
  std::vector<core::ActionCall> segment;
  for (std::size_t i = first; i < plan.size(); ++i) segment.push_back(plan[i].call);
  std::vector<core::Proposition> supplied;
  for (const core::ActionCall& locate : replanning.locate) {
    if (locate == segment.front()) continue;
    candidate.calls.push_back(locate);
    for (core::Proposition& found : EffectsOf(context.knowledge.kb, locate)) {
      supplied.push_back(std::move(found));
    }
  }
  candidate.calls.insert(candidate.calls.end(), segment.begin(), segment.end());
  candidate.violation = KernelViolation(context.knowledge, context.actions, segment, supplied,
                                        replanning.discarded, believed);
  return candidate;
}

std::string PropositionsText(const std::vector<core::Proposition>& propositions) {
  std::string text;
  for (const core::Proposition& p : propositions) {
    text += (text.empty() ? "" : ", ") + core::ToString(p);
  }
  return text.empty() ? "none" : text;
}

}  // namespace

std::vector<PlanStep> PlanThroughFailure(const core::ExecutionTrace& trace, int failed_node) {
  std::vector<PlanStep> plan;
  const core::TraceNode* failed = trace.Find(failed_node);
  if (failed == nullptr) return plan;
  for (const core::TraceNode& node : trace.nodes()) {
    if (node.id == failed_node) break;
    if (node.origin == core::NodeOrigin::kPlan) plan.push_back({node.id, node.call});
  }
  if (failed->origin != core::NodeOrigin::kPlan) {
    // a repeat (by an earlier patch) of a plan step: the plan through that step
    for (std::size_t i = plan.size(); i-- > 0;) {
      if (plan[i].call == failed->call) {
        plan.resize(i + 1);
        return plan;
      }
    }
  }
  plan.push_back({failed->id, failed->call});
  return plan;
}

std::vector<core::Proposition> BeliefsUsedBy(const core::KnowledgeBase& kb,
                                             const core::ActionCall& call) {
  std::vector<core::Proposition> beliefs;
  const core::ActionModel* model = kb.FindAction(call.action);
  if (model == nullptr) return beliefs;
  const core::Bindings bindings = model->Bind(call.args);
  for (const core::FailureReason& reason : model->failure_reasons) {
    if (reason.kind == core::FailureKind::kPrecondition ||
        reason.kind == core::FailureKind::kInformation) {
      beliefs.push_back(core::Substitute(reason.what, bindings));
    }
  }
  return beliefs;
}

std::optional<std::string> KernelViolation(const core::Knowledge& knowledge,
                                           const core::ActionLibrary& actions,
                                           const std::vector<core::ActionCall>& segment,
                                           std::vector<core::Proposition> supplied,
                                           const std::vector<core::Proposition>& discarded,
                                           const core::WorldModel& world) {
  for (const core::ActionCall& call : segment) {
    const core::ActionModel* model = knowledge.kb.FindAction(call.action);
    const core::ActionRoutines* routines = actions.Find(call.action);
    if (model == nullptr || routines == nullptr) return "no model or routines for " + call.action;
    const core::Bindings bindings = model->Bind(call.args);
    std::vector<core::Condition> kernel;
    for (const core::FailureReason& reason : model->failure_reasons) {
      if (reason.kind == core::FailureKind::kOperational) continue;
      core::Condition condition{reason.kind, core::Substitute(reason.what, bindings)};
      if (!Supplied(supplied, condition.what)) kernel.push_back(std::move(condition));
    }
    const core::InitiateResult initiated = routines->Initiate(call, kernel, world);
    if (initiated.parameter_error) return core::ToString(call) + ": " + *initiated.parameter_error;
    for (const core::ConditionCheck& check : initiated.checks) {
      const bool was_discarded =
          std::find(discarded.begin(), discarded.end(), check.condition.what) != discarded.end();
      if (auto violation = CheckViolation(check, call, was_discarded)) return violation;
    }
    for (core::Proposition& effect : EffectsOf(knowledge.kb, call)) {
      supplied.push_back(std::move(effect));
    }
  }
  return std::nullopt;
}

Replanning Replan(const core::RecoveryContext& context) {
  Replanning replanning;
  const core::TraceNode* failed = context.trace.Find(context.failed_node);
  if (failed == nullptr) {
    replanning.patch.why = "no failed node to replan from";
    return replanning;
  }
  const std::vector<PlanStep> plan = PlanThroughFailure(context.trace, context.failed_node);
  const core::KnowledgeBase& kb = context.knowledge.kb;
  replanning.discarded = BeliefsUsedBy(kb, failed->call);
  // the objects to find again, and the belief without their LOCATION
  for (const std::string& object : ObjectsToRelocate(context.actions, failed->call, plan)) {
    const core::Condition location{core::FailureKind::kInformation, {"LOCATION", {object}}};
    const std::vector<core::Step> finders = core::FindAchievingSteps(kb, location);
    if (finders.empty()) continue;
    replanning.relocated.push_back(object);
    for (const core::Step& step : finders) replanning.locate.push_back({step.name, step.args, ""});
  }
  core::WorldModel believed = context.world;
  ForgetRelocated(replanning, &believed);
  const std::string discarded = "discarded the beliefs " + core::ToString(failed->call) +
                                " used (" + PropositionsText(replanning.discarded) + ")";
  std::vector<std::string> rejected;
  for (std::size_t first = plan.size(); first-- > 0;) {
    const std::string step =
        context.trace.Find(plan[first].node)->label + " " + core::ToString(plan[first].call);
    const Candidate candidate = Reenter(context, believed, replanning, plan, first);
    if (candidate.violation) {
      rejected.push_back("not " + step + ": " + *candidate.violation);
      continue;
    }
    replanning.reentry = plan[first];
    PatchPlan& patch = replanning.patch;
    for (const core::ActionCall& call : candidate.calls) {
      patch.steps.push_back(core::Step{call.action, call.args, {}});
      patch.actions.push_back(core::ToString(call));
    }
    patch.ok = true;
    patch.why = discarded + "; re-enter the plan at " + step +
                ", the latest step whose kernel holds after LOCATE" +
                (rejected.empty() ? "" : " (" + Joined(rejected) + ")");
    return replanning;
  }
  replanning.patch.why = discarded + "; no step of the plan through " + failed->label +
                         " has its kernel true after LOCATE (" + Joined(rejected) + ")";
  return replanning;
}

void ForgetRelocated(const Replanning& replanning, core::WorldModel* world) {
  for (const std::string& object : replanning.relocated) world->Object(object).located = false;
}

core::RecoveryDecision ReplanRecoveryHandler::Recover(core::RecoveryContext& context) {
  RecoveryEpisode episode = StartEpisode(context);
  const Replanning replanning = Replan(context);
  episode.why = replanning.patch.why;
  core::RecoveryDecision decision =
      budget().Decide(context, replanning.patch, "REPLAN: ", std::move(episode));
  if (decision.kind == core::RecoveryDecision::Kind::kPatch) {
    ForgetRelocated(replanning, &context.world);
  }
  return decision;
}

}  // namespace mend::recovery
