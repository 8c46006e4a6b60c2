#include "tools/campaign/discovery/outcome_discovery_handler.h"

#include <mujoco/mujoco.h>

#include <cctype>

#include "recovery/explanation.h"
#include "recovery/mend_recovery_handler.h"
#include "render/gl_context.h"

namespace mend::campaign {
namespace {

constexpr int kSnapshotWidth = 640, kSnapshotHeight = 480;

std::string StatusName(core::TestReading::Status status) {
  switch (status) {
    case core::TestReading::Status::kRead:
      return "read";
    case core::TestReading::Status::kUnknownTest:
      return "unknown-test";
    case core::TestReading::Status::kNoReading:
      return "no-reading";
  }
  return "error";
}

TestValue ValueOf(const recovery::OutcomeTest& test, const core::TestReading& reading) {
  return {test.name, test.kind == recovery::OutcomeTest::Kind::kAcquire, StatusName(reading.status),
          reading.status == core::TestReading::Status::kRead && reading.value, reading.detail};
}

}  // namespace

//----------------------------------------------------------------------------------------------
// PhysicsSnapshot

PhysicsSnapshot::PhysicsSnapshot(sim::World* world, sim::ErrorSources* errors)
    : world_(world),
      data_(mj_makeData(world->model())),
      set_points_(world->set_points()),
      errors_(errors),
      errors_state_(errors ? *errors : sim::ErrorSources()) {
  mj_copyData(data_, world->model(), world->data());
}

PhysicsSnapshot::~PhysicsSnapshot() {
  mj_deleteData(data_);
}

void PhysicsSnapshot::Restore() const {
  // a fault is cleared only by a reset; the state is overwritten right after
  if (!world_->fault().empty()) world_->ResetToHome(0);
  mj_copyData(world_->data(), world_->model(), data_);
  world_->set_points() = set_points_;
  if (errors_ != nullptr) *errors_ = errors_state_;
}

const TestValue* FindReading(const DiscoveryObservation& observation, const std::string& test) {
  for (const std::vector<TestValue>* values : {&observation.tests, &observation.probes}) {
    for (const TestValue& v : *values) {
      if (v.test == test) return &v;
    }
  }
  return nullptr;
}

std::string UncataloguedKind(const std::string& description) {
  std::string kind = description.substr(0, description.find_first_of(":;"));
  const std::size_t digit = kind.find_first_of("0123456789");
  if (digit != std::string::npos) kind.erase(digit);
  while (!kind.empty() && std::isspace(static_cast<unsigned char>(kind.back()))) kind.pop_back();
  return kind.empty() ? "uncatalogued" : kind;
}

ChainValue RunChain(recovery::MendRecoveryHandler& mend, core::RecoveryContext& context,
                    core::RecoveryDecision* decision) {
  const std::size_t before = mend.episodes().size();
  core::RecoveryDecision made = mend.Recover(context);
  if (decision != nullptr) *decision = std::move(made);
  ChainValue chain;
  if (mend.episodes().size() == before) return chain;
  const recovery::RecoveryEpisode& episode = mend.episodes().back();
  if (episode.chosen) chain.explanation = recovery::ToString(*episode.chosen);
  chain.decider = episode.decider;
  if (episode.outcome) chain.moa = MoaValueOf(*episode.outcome);
  chain.decision = std::string(recovery::DecisionName(episode.decision));
  chain.why = episode.why;
  return chain;
}

MoaValue MoaValueOf(const recovery::OutcomeAnalysis& analysis) {
  MoaValue value;
  value.result = std::string(recovery::OutcomeResultName(analysis.result));
  if (analysis.result == recovery::OutcomeAnalysis::Result::kIdentified) {
    value.identified = analysis.identified;
  }
  value.why = analysis.why;
  value.human_aid = analysis.human_aid;
  for (const recovery::OutcomeTestRun& run : analysis.tests_run) {
    value.tests_run.push_back(
        {run.test, StatusName(run.reading.status),
         run.reading.status == core::TestReading::Status::kRead && run.reading.value,
         run.eliminated});
  }
  return value;
}

//----------------------------------------------------------------------------------------------
// DiscoveryHandler

DiscoveryHandler::DiscoveryHandler(const recovery::OutcomeModel& model, std::string rock_body,
                                   SnapshotWanted snapshot_wanted,
                                   const recovery::OutcomeModels* chain,
                                   std::optional<recovery::BayesOptions> bayes,
                                   std::vector<std::string> probes)
    : model_(model),
      rock_body_(std::move(rock_body)),
      snapshot_wanted_(std::move(snapshot_wanted)),
      chain_(chain),
      bayes_(std::move(bayes)),
      probes_(std::move(probes)) {}

void DiscoveryHandler::SetWorld(sim::World* world, sim::ErrorSources* errors) {
  world_ = world;
  errors_ = errors;
  before_ = sim::CaptureRock(*world, rock_body_);
}

void DiscoveryHandler::OnEvent(const core::TraceEvent& event) {
  if (world_ == nullptr) return;
  // the action's node, as ACTION-INITIATOR takes it up: "MOVE-HAND-TO-GRASP(ROCK1)"
  if (node_ < 0 && event.kind == core::EventKind::kTransition &&
      event.to == core::Activity::kActionInitiator &&
      event.text.rfind(model_.action + "(", 0) == 0) {
    node_ = event.node;
    before_ = sim::CaptureRock(*world_, rock_body_);
  }
  // its primitives all completed: FINISH-UP has updated the world model
  if (event.kind == core::EventKind::kWorldUpdated && event.node == node_ && node_ >= 0 &&
      observation_.kind == DiscoveryObservation::Kind::kNotReached) {
    observation_.kind = DiscoveryObservation::Kind::kNoFailure;
    Label();
  }
}

void DiscoveryHandler::Label() {
  const PhysicsSnapshot state(world_);
  world_->Forward();
  observation_.label = sim::LabelMoveHandToGrasp(*world_, before_, rock_body_);
  observation_.labelled = true;
  observation_.snapshot.reset();
  if (observation_.kind == DiscoveryObservation::Kind::kActionFailed &&
      observation_.label.outcome == "uncatalogued" && snapshot_wanted_ &&
      snapshot_wanted_(UncataloguedKind(observation_.label.description))) {
    render::EnsureThreadGlContext();
    render::CameraRenderer renderer(world_->model(), {.shadows = true, .multisamples = -1});
    observation_.snapshot =
        renderer.Render(world_->data(), world_->index().overview, kSnapshotWidth, kSnapshotHeight);
  }
  state.Restore();
}

TestValue DiscoveryHandler::ReadFromFailure(const std::string& test, core::RecoveryContext& context,
                                            const core::MoaInput& input,
                                            const core::ActionRoutines& routines,
                                            const PhysicsSnapshot& physics,
                                            const core::WorldModel& belief) {
  // from the failure state, with the belief at the failure
  physics.Restore();
  context.world = belief;
  const double start = world_->data()->time;
  const core::TestReading reading =
      routines.RunInformationTest(test, input, context.gatherer, &context.world);
  TestValue value{test,
                  true,
                  StatusName(reading.status),
                  reading.status == core::TestReading::Status::kRead && reading.value,
                  reading.detail,
                  world_->data()->time - start};
  if (!world_->fault().empty()) {
    value.status = "fault";
    value.value = false;
    value.detail = world_->fault();
  }
  return value;
}

std::vector<TestValue> DiscoveryHandler::ReadEveryTest(core::RecoveryContext& context,
                                                       const core::MoaInput& input,
                                                       const core::ActionRoutines& routines,
                                                       const PhysicsSnapshot& physics,
                                                       const core::WorldModel& belief) {
  std::vector<TestValue> values;
  for (const recovery::OutcomeTest& test : model_.tests) {
    if (test.kind == recovery::OutcomeTest::Kind::kFeedback) {
      values.push_back(ValueOf(test, routines.ReadFeedbackTest(test.name, input, context.world)));
      continue;
    }
    values.push_back(ReadFromFailure(test.name, context, input, routines, physics, belief));
  }
  physics.Restore();
  context.world = belief;
  return values;
}

core::RecoveryDecision DiscoveryHandler::Recover(core::RecoveryContext& context) {
  const core::TraceNode* node = context.trace.Find(context.failed_node);
  const std::string action = node == nullptr ? "" : node->call.action;
  const std::string failure = ToString(context.failure);
  if (mend_ != nullptr) {
    // a failure after the chain's decision was carried out: policy mend goes on recovering
    core::RecoveryDecision decision;
    const ChainValue later = RunChain(*mend_, context, &decision);
    ChainValue& chain = *observation_.chain;
    chain.follow_up.push_back(later.decision.empty() ? "no episode"
                                                     : later.decision + ": " + later.why);
    if (later.decision == recovery::DecisionName(recovery::RecoveryEpisode::Decision::kHumanAid)) {
      chain.recovery_asked_for_aid = true;
    }
    return decision;
  }
  if (action != model_.action || observation_.kind == DiscoveryObservation::Kind::kActionFailed) {
    // the failure that ended the plan: before the action, or after it completed (e.g. a
    // GRASP that closed on nothing after an untriggered OUTSIDE-GRASP)
    if (observation_.kind == DiscoveryObservation::Kind::kNotReached ||
        observation_.kind == DiscoveryObservation::Kind::kNoFailure) {
      observation_.failure = failure;
      observation_.failed_action = action;
    }
    return core::RecoveryDecision::Abort("outcome discovery: " + action + " failed (" + failure +
                                         "); the trial ends here");
  }
  observation_.failure = failure;
  observation_.failed_action = action;
  // a failure before the action moved (a false constraint, no interpretation) has no outcome
  if (context.replies.empty()) {
    observation_.kind = DiscoveryObservation::Kind::kNotExecuted;
    return core::RecoveryDecision::Abort("outcome discovery: " + action + " did not run (" +
                                         failure + "); the trial ends here");
  }
  observation_.kind = DiscoveryObservation::Kind::kActionFailed;
  Label();
  const core::ActionRoutines* routines = context.actions.Find(action);
  if (routines == nullptr || world_ == nullptr) {
    return core::RecoveryDecision::Abort("outcome discovery: no routines for " + action);
  }
  // the failure state: physics and belief, restored before each information-gathering test
  const PhysicsSnapshot physics(world_, errors_);
  const core::WorldModel belief = context.world;
  const core::HandFrame failure_hand = context.world.hand().frame;
  const core::MoaInput input{node->call, context.replies, failure_hand, context.failure};
  observation_.tests = ReadEveryTest(context, input, *routines, physics, belief);
  for (const std::string& probe : probes_) {
    observation_.probes.push_back(
        ReadFromFailure(probe, context, input, *routines, physics, belief));
  }
  physics.Restore();
  context.world = belief;
  // then MEND's own analysis, from the same state
  observation_.moa = MoaValueOf(recovery::RunOutcomeAnalysis(model_, context, {}, bayes_));
  if (chain_ != nullptr) {
    // the chain from the same state, and the trial goes on under its decision
    physics.Restore();
    context.world = belief;
    mend_ =
        std::make_unique<recovery::MendRecoveryHandler>(*chain_, recovery::FraOptions{}, bayes_);
    core::RecoveryDecision decision;
    observation_.chain = RunChain(*mend_, context, &decision);
    return decision;
  }
  return core::RecoveryDecision::Abort("outcome discovery: " + action + " failed (" + failure +
                                       "); outcome " + observation_.label.outcome +
                                       ", MOA: " + observation_.moa->result + " " +
                                       observation_.moa->identified);
}

}  // namespace mend::campaign
