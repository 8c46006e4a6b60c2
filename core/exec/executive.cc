#include "core/exec/executive.h"

#include <algorithm>

#include "core/plan/instantiate.h"

namespace mend::core {
namespace {

// The declared conditions of `model` that ACTION-INITIATOR checks, instantiated for `call`.
std::vector<Condition> DeclaredConditions(const ActionModel& model, const ActionCall& call) {
  std::vector<Condition> conditions;
  const Bindings bindings = model.Bind(call.args);
  for (const FailureReason& reason : model.failure_reasons) {
    if (reason.kind == FailureKind::kOperational) continue;
    conditions.push_back(Condition{reason.kind, Substitute(reason.what, bindings)});
  }
  return conditions;
}

std::string CheckText(const ConditionCheck& check) {
  return std::string(FailureKindRelation(check.condition.kind)) + " " +
         ToString(check.condition.what) + ": " + std::string(VerdictName(check.judgement.verdict)) +
         " (" + check.judgement.why + ")";
}

std::string CallsText(const std::vector<ActionCall>& calls) {
  std::string text;
  for (const ActionCall& call : calls) text += (text.empty() ? "" : "; ") + ToString(call);
  return text;
}

}  // namespace

std::string_view RunStatusName(RunStatus status) {
  switch (status) {
    case RunStatus::kAchieved:
      return "ACHIEVED";
    case RunStatus::kAborted:
      return "ABORTED";
    case RunStatus::kBadInput:
      return "BAD-INPUT";
  }
  return "BAD-INPUT";
}

Executive::Executive(const Knowledge& knowledge, const ActionLibrary& actions, ArmUnit& arm,
                     EyeUnit& eye, RecoveryHandler& recovery, ExecutiveOptions options)
    : knowledge_(knowledge),
      actions_(actions),
      arm_(arm),
      eye_(eye),
      recovery_(recovery),
      options_(options) {}

RunResult Executive::Run(const PlanRequest& request) {
  RunResult result;
  primitives_sent_ = 0;
  Transition(Activity::kPlanInitiator, -1, CallText(request.plan, request.args));
  if (!InitiatePlan(request, &result)) {
    result.status = RunStatus::kBadInput;
    result.report = "MEND: cannot run " + CallText(request.plan, request.args);
    for (const Diagnostic& d : result.diagnostics) result.report += "\n" + FormatDiagnostic(d);
    CompletePlan(&result);
    return result;
  }
  result.status = RunStatus::kAchieved;
  while (const std::optional<int> next = trace_.next()) {
    if (result.nodes_executed >= options_.max_node_executions) {
      result.status = RunStatus::kAborted;
      result.failed_node = *next;
      result.report = "MEND: " + trace_.plan() + " aborted: more than " +
                      std::to_string(options_.max_node_executions) + " nodes executed";
      break;
    }
    ++result.nodes_executed;
    if (RunNode(*next, &result) == Flow::kStop) break;
  }
  if (result.status == RunStatus::kAchieved) {
    result.report = "MEND: " + trace_.plan() +
                    " achieved: " + std::to_string(result.nodes_executed) + " nodes, " +
                    std::to_string(primitives_sent_) + " primitives";
  }
  CompletePlan(&result);
  return result;
}

bool Executive::InitiatePlan(const PlanRequest& request, RunResult* result) {
  Parsed<std::vector<ActionCall>> calls =
      InstantiatePlan(knowledge_.plans, knowledge_.kb, request.plan, request.args);
  result->diagnostics = std::move(calls.diagnostics);
  if (calls.ok()) {
    for (const ActionCall& call : *calls.value) {
      if (actions_.Find(call.action) == nullptr) {
        result->diagnostics.push_back(MakeError(SourceLocation{"<request>", 0, 0},
                                                "action " + call.action + " has no routines"));
      }
    }
  }
  if (HasErrors(result->diagnostics)) return false;
  world_.Reset();
  for (const StationDescriptor& station : request.stations) world_.AddStation(station);
  for (const FrameDescriptor& frame : request.frames) world_.AddFrame(frame);
  for (const PriorObjectKnowledge& prior : request.prior) {
    ObjectDescriptor& object = world_.Object(prior.object);
    object.known_graspable = prior.graspable;
    object.known_movable = prior.movable;
  }
  world_.SetMaxSeparation(arm_.MaxSeparation());
  trace_.Build(CallText(request.plan, request.args), *calls.value);
  // the hand state descriptor starts from what the ARM senses now
  Send(Primitive::Sense(), -1, Activity::kPlanInitiator);
  return true;
}

Executive::Flow Executive::RunNode(int id, RunResult* result) {
  trace_.Find(id)->status = NodeStatus::kExecuting;
  NodeFailure failure;
  std::vector<PrimitiveReply> replies;
  switch (InitiateNode(id, &failure)) {
    case Initiation::kInserted:
      trace_.Find(id)->status = NodeStatus::kPending;
      return Flow::kContinue;
    case Initiation::kFailed:
      return HandleFailure(id, failure, replies, result);
    case Initiation::kProceed:
      break;
  }
  std::optional<NodeFailure> failed = InterpretNode(id, &replies);
  if (!failed) failed = CompleteNode(id, replies);
  if (failed) return HandleFailure(id, *failed, replies, result);
  trace_.Find(id)->status = NodeStatus::kCompleted;
  trace_.AdvancePast(id);
  return Flow::kContinue;
}

Executive::Initiation Executive::InitiateNode(int id, NodeFailure* failure) {
  const TraceNode& node = *trace_.Find(id);
  Transition(Activity::kActionInitiator, id, ToString(node.call));
  const ActionModel* model = knowledge_.kb.FindAction(node.call.action);
  const ActionRoutines* routines = actions_.Find(node.call.action);
  if (model == nullptr || routines == nullptr) {
    *failure = NodeFailure{FailureSource::kInterpretation, Completion::kCompleted,
                           "no model or routines for " + node.call.action, ""};
    return Initiation::kFailed;
  }
  const InitiateResult initiated =
      routines->Initiate(node.call, DeclaredConditions(*model, node.call), world_);
  if (initiated.parameter_error) {
    *failure = NodeFailure{FailureSource::kParameter, Completion::kCompleted,
                           *initiated.parameter_error, ""};
    return Initiation::kFailed;
  }
  for (const ConditionCheck& check : initiated.checks) {
    Emit(EventKind::kConditionChecked, id, CheckText(check));
    if (check.judgement.verdict == Verdict::kUnverified) {
      trace_.MarkUnverified(id, UnverifiedMark{check.condition.kind, check.condition.what});
      Emit(EventKind::kUnverified, id, ToString(check.condition.what));
    }
  }
  for (const ConditionCheck& check : initiated.checks) {
    if (check.judgement.verdict == Verdict::kFalse) return AchieveFirst(id, check, failure);
  }
  return Initiation::kProceed;
}

Executive::Initiation Executive::AchieveFirst(int id, const ConditionCheck& check,
                                              NodeFailure* failure) {
  const Proposition& what = check.condition.what;
  *failure =
      NodeFailure{check.condition.kind == FailureKind::kConstraint ? FailureSource::kConstraint
                                                                   : FailureSource::kPrecondition,
                  Completion::kCompleted, ToString(what), check.judgement.why};
  if (check.condition.kind == FailureKind::kConstraint) return Initiation::kFailed;
  const std::vector<Proposition>& tried = trace_.Find(id)->achieved_first;
  if (std::find(tried.begin(), tried.end(), what) != tried.end()) {
    failure->detail += "; still false after the steps inserted to achieve it";
    return Initiation::kFailed;
  }
  Transition(Activity::kPlanPatcher, id, "achieve " + ToString(what));
  std::vector<ActionCall> calls;
  for (const core::Step& step :
       recovery_.AchievePrecondition(PreconditionContext{knowledge_, trace_, id, check, world_})) {
    Parsed<std::vector<ActionCall>> expanded =
        InstantiateStep(knowledge_.plans, knowledge_.kb, step, {});
    if (!expanded.ok()) return Initiation::kFailed;
    calls.insert(calls.end(), expanded.value->begin(), expanded.value->end());
  }
  if (calls.empty()) return Initiation::kFailed;
  trace_.Find(id)->achieved_first.push_back(what);
  const std::string label = trace_.Find(id)->label;
  trace_.InsertBefore(id, calls, NodeOrigin::kPrecondition,
                      "to achieve " + ToString(what) + " for " + label);
  Emit(EventKind::kNodesInserted, id,
       CallsText(calls) + " before " + label + " to achieve " + ToString(what));
  return Initiation::kInserted;
}

std::optional<NodeFailure> Executive::InterpretNode(int id, std::vector<PrimitiveReply>* replies) {
  const ActionCall call = trace_.Find(id)->call;
  Transition(Activity::kActionInterpreter, id);
  const Interpretation interpretation = actions_.Find(call.action)->Interpret(call, world_);
  if (interpretation.error) {
    return NodeFailure{FailureSource::kInterpretation, Completion::kCompleted,
                       *interpretation.error, ""};
  }
  for (std::size_t i = 0; i < interpretation.primitives.size(); ++i) {
    if (i > 0) Transition(Activity::kActionInterpreter, id);
    replies->push_back(Send(interpretation.primitives[i], id, Activity::kExecute));
    const PrimitiveReply& reply = replies->back();
    if (reply.completion != Completion::kCompleted) {
      return NodeFailure{FailureSource::kCompletionMessage, reply.completion,
                         std::string(CompletionName(reply.completion)),
                         IsEyePrimitive(reply.request.kind) ? reply.eye.detail : reply.arm.detail};
    }
  }
  return std::nullopt;
}

std::optional<NodeFailure> Executive::CompleteNode(int id,
                                                   const std::vector<PrimitiveReply>& replies) {
  const ActionCall call = trace_.Find(id)->call;
  Transition(Activity::kActionCompletor, id);
  const FinishUpResult finished = actions_.Find(call.action)->FinishUp(call, replies, &world_);
  Emit(EventKind::kWorldUpdated, id, WorldSummary(call));
  if (finished.ok()) return std::nullopt;
  return NodeFailure{FailureSource::kPostcondition, Completion::kCompleted,
                     *finished.failed_postcondition, finished.detail};
}

Executive::Flow Executive::HandleFailure(int id, const NodeFailure& failure,
                                         const std::vector<PrimitiveReply>& replies,
                                         RunResult* result) {
  trace_.RecordFailure(id, failure);
  Emit(EventKind::kFailure, id, ToString(failure));
  recovering_node_ = id;
  result->failed_node = id;
  result->status = RunStatus::kAborted;
  Transition(Activity::kRecovery, id);
  RecoveryContext context{knowledge_, actions_, trace_, id, failure, replies, world_, *this};
  if (failure.completion == Completion::kSimulationFault) {
    result->report = AbortReport(context, "The simulation became invalid: the trial is void.");
    return Flow::kStop;
  }
  const RecoveryDecision decision = recovery_.Recover(context);
  recovering_node_ = -1;
  std::vector<ActionCall> calls;
  for (const core::Step& step : decision.steps) {
    Parsed<std::vector<ActionCall>> expanded =
        InstantiateStep(knowledge_.plans, knowledge_.kb, step, {});
    if (!expanded.ok()) {
      result->report =
          AbortReport(context, "Recovery step " + CallText(step.name, step.args) +
                                   " cannot be run: " + expanded.diagnostics.front().message);
      return Flow::kStop;
    }
    calls.insert(calls.end(), expanded.value->begin(), expanded.value->end());
  }
  if (decision.kind == RecoveryDecision::Kind::kAbort) {
    result->report = decision.explanation;
    return Flow::kStop;
  }
  result->status = RunStatus::kAchieved;
  result->failed_node.reset();
  trace_.SpliceAfter(id, calls, NodeOrigin::kRecovery, decision.explanation);
  Emit(EventKind::kNodesInserted, id,
       (calls.empty() ? "nothing" : CallsText(calls)) + " after " + trace_.Find(id)->label + ": " +
           decision.explanation);
  return Flow::kContinue;
}

void Executive::CompletePlan(RunResult* result) {
  result->primitives_sent = primitives_sent_;
  Transition(Activity::kPlanCompletor);
  Emit(EventKind::kPlanFinished, -1,
       std::string(RunStatusName(result->status)) + ": " + result->report);
  Transition(Activity::kIdle);
}

PrimitiveReply Executive::Send(const Primitive& primitive, int node, Activity waiting) {
  const std::string request = Describe(primitive);
  Emit(EventKind::kPrimitiveSent, node, request);
  const Activity back = activity_;
  if (waiting != activity_) Transition(waiting, node);
  PrimitiveReply reply = SendPrimitive(primitive, arm_, eye_);
  ++primitives_sent_;
  const std::string answer = Describe(reply);
  Emit(EventKind::kCompletionReceived, node, answer);
  if (!IsEyePrimitive(primitive.kind)) world_.UpdateHand(reply.arm);
  if (TraceNode* traced = node >= 0 ? trace_.Find(node) : nullptr) {
    traced->messages.push_back(request);
    traced->messages.push_back(answer);
  }
  if (waiting == Activity::kAcquire) Transition(back, node);
  return reply;
}

PrimitiveReply Executive::Acquire(const Primitive& primitive) {
  return Send(primitive, recovering_node_, Activity::kAcquire);
}

void Executive::Transition(Activity to, int node, std::string text) {
  const Activity from = activity_;
  activity_ = to;
  Notify(EventKind::kTransition, from, node, std::move(text));
}

void Executive::Emit(EventKind kind, int node, std::string text) {
  Notify(kind, activity_, node, std::move(text));
}

void Executive::Notify(EventKind kind, Activity from, int node, std::string text) {
  TraceEvent event;
  event.kind = kind;
  event.from = from;
  event.to = activity_;
  event.node = node;
  if (const TraceNode* traced = node >= 0 ? trace_.Find(node) : nullptr) {
    event.node_label = traced->label;
  }
  event.text = std::move(text);
  for (ExecutiveObserver* observer : observers_) observer->OnEvent(event);
}

std::string Executive::WorldSummary(const ActionCall& call) const {
  const HandDescriptor& hand = world_.hand();
  std::string text = "hand " + FormatVec3(hand.frame.position) + " GRASP-STATE " +
                     std::string(GraspStateName(hand.grasp_state()));
  if (!hand.grasp_object().empty()) text += " " + hand.grasp_object();
  for (const std::string& arg : call.args) {
    if (const ObjectDescriptor* object = world_.FindObject(arg)) {
      text += "; " + arg + " " + ToString(object->abstract_location()) + " at " +
              FormatVec3(world_.ObjectLocation(arg));
    } else if (const StationDescriptor* station = world_.FindStation(arg)) {
      text += "; " + arg + " OCCUPANCY " + (station->occupied() ? station->occupant() : "none");
    }
  }
  return text;
}

}  // namespace mend::core
