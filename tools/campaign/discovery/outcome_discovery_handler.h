// Outcome discovery's probe inside one trial (`mend discover`): a recovery handler that, on the
// first failure of the modelled action, labels what really happened (sim/truth/outcome_labeller.h),
// reads every test of the outcome model in that same physical state, then runs MEND's own
// multiple outcome analysis and aborts the trial; with the chain (policy mend), runs it from
// the same state and lets the trial go on under it. Scoring only: the labels never reach MEND.
#ifndef MEND_TOOLS_CAMPAIGN_DISCOVERY_OUTCOME_DISCOVERY_HANDLER_H_
#define MEND_TOOLS_CAMPAIGN_DISCOVERY_OUTCOME_DISCOVERY_HANDLER_H_

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/exec/recovery_handler.h"
#include "core/exec/trace_event.h"
#include "recovery/bayes_outcome_analysis.h"
#include "recovery/mend_recovery_handler.h"
#include "recovery/moa_recovery_handler.h"
#include "recovery/multiple_outcome_analysis.h"
#include "recovery/outcome_model.h"
#include "render/camera_renderer.h"
#include "sim/errors/error_sources.h"
#include "sim/physics/world.h"
#include "sim/truth/outcome_labeller.h"

namespace mend::campaign {

//----------------------------------------------------------------------------------------------
// Physics state

// Everything of a World that changes while it runs: its mjData (copied whole) and the servo
// set points, and with them the state of the arm's error sources (the random streams of the
// servo errors and the sensor noise), so that what runs after a restore draws the same errors.
// Restoring one puts the simulation back exactly where it was (a fault is cleared). The World
// and the error sources must outlive the snapshot.
class PhysicsSnapshot {
 public:
  explicit PhysicsSnapshot(sim::World* world, sim::ErrorSources* errors = nullptr);
  ~PhysicsSnapshot();
  PhysicsSnapshot(const PhysicsSnapshot&) = delete;
  PhysicsSnapshot& operator=(const PhysicsSnapshot&) = delete;

  // Puts the world back into the captured state.
  void Restore() const;

 private:
  sim::World* world_;
  mjData* data_ = nullptr;
  sim::ServoSetPoints set_points_;
  sim::ErrorSources* errors_;
  sim::ErrorSources errors_state_;
};

//----------------------------------------------------------------------------------------------
// What one trial shows

// One test of the model read in the failure state.
struct TestValue {
  std::string test;
  bool acquire = false;  // an information-gathering action (else a feedback test)
  std::string status;    // "read", "no-reading", "unknown-test", "fault", "error"
  bool value = false;    // meaningful when status == "read"
  std::string detail;    // the numbers behind it
  double seconds = 0;    // the simulated time it took (information-gathering actions)
  bool read() const { return status == "read"; }
};

// One test as MEND's analysis ran it.
struct MoaTestValue {
  std::string test;
  std::string status;  // as in TestValue
  bool value = false;
  std::vector<std::string> eliminated;
};

// MEND's multiple outcome analysis of the failure.
struct MoaValue {
  std::string result;      // "identified", "ambiguous", "anomaly"
  std::string identified;  // the outcome, or "" when none was
  std::vector<MoaTestValue> tests_run;
  std::string why;
  bool human_aid = false;  // identified an outcome whose recovery is HUMAN-AID
  // MOA reported the state as beyond what MEND can recover: it eliminated every outcome, or it
  // identified one the model knows MEND cannot recover (HUMAN-AID)
  bool reported_anomaly() const { return result == "anomaly" || human_aid; }
};

// What MEND's whole chain (policy mend: FRA, then DECIDER, then MOA when DECIDER sends the
// reason there) concluded about the failure, run from the failure state.
// The chain's decision is then carried out: the trial goes on under policy mend, and the
// episodes of the failures that follow are kept (thesis 5.2.5: a state MOA took for a
// catalogued outcome it is not shows itself when that outcome's recovery fails).
struct ChainValue {
  std::string explanation;      // FRA's chosen explanation ("" when none)
  std::string decider;          // DECIDER's class of it
  std::optional<MoaValue> moa;  // when DECIDER sent it to multiple outcome analysis
  std::string decision;         // the episode's decision: "patched", "human_aid", ...
  std::string why;
  // the later episodes of the trial, in order: "decision: why"
  std::vector<std::string> follow_up;
  // a later episode asked for human aid: MEND reported that it could not go on (no
  // explanation, a constraint, an empty candidate set) instead of recovering a wrong outcome
  bool recovery_asked_for_aid = false;
  bool lifted = false;  // the ground truth at the trial's end: the rock lifted (scoring only)

  // MOA identified an outcome and the recovery that followed asked for aid: the anomaly
  // reported by the recovery (thesis 5.2.5, the second kind of anomalous situation)
  bool anomaly_after_recovery() const {
    return moa && moa->result == "identified" && recovery_asked_for_aid;
  }
  // the chain reported the state as beyond its knowledge rather than take it for a wrong
  // outcome: its MOA eliminated every outcome, it asked for human aid at once, or the
  // recovery that followed its decision (an outcome's, or a SIMPLE reason's) asked for it
  bool reported_anomaly() const {
    return (moa && moa->reported_anomaly()) || decision == "human_aid" || recovery_asked_for_aid;
  }
};

struct DiscoveryObservation {
  enum class Kind {
    kNotReached,    // the plan ended before the action ran (e.g. an earlier action failed)
    kNotExecuted,   // the action failed before it moved (e.g. a constraint): no outcome
    kActionFailed,  // the action failed: labelled, tests read, MOA run
    kNoFailure,     // the action completed; labelled as it completed, MOA did not run
  };
  Kind kind = Kind::kNotReached;
  std::string failure;        // the action's failure, or the failure that ended the plan
  std::string failed_action;  // the action of that failure ("" when none)
  bool labelled = false;
  sim::OutcomeLabel label;          // truth at the failure (or at completion for kNoFailure)
  std::vector<TestValue> tests;     // kActionFailed: every test of the model, in model order
  std::vector<TestValue> probes;    // kActionFailed: every probe asked for, in that order
  std::optional<MoaValue> moa;      // kActionFailed
  std::optional<ChainValue> chain;  // kActionFailed, when the chain was asked for
  std::optional<render::CameraImage> snapshot;  // the overview camera at the labelling
};

// The reading of `test` in `observation`: among its model tests, then its probes; null if
// neither has it.
const TestValue* FindReading(const DiscoveryObservation& observation, const std::string& test);

// Decides whether an uncatalogued state of kind `kind` (UncataloguedKind) is worth a
// snapshot; empty: never.
using SnapshotWanted = std::function<bool(const std::string& kind)>;

// The first clause of an uncatalogued label's description, without numbers: "rock knocked
// over", "rock pushed away", "the arm on the rock", "palm on the rock outside the fingers".
std::string UncataloguedKind(const std::string& description);

//----------------------------------------------------------------------------------------------
// The probe

// Install as the trial's recovery handler and as an executive observer, and give it the world
// from RunTrial's world_ready. It captures the rock when `model.action` is initiated, labels the
// truth when it completes and, on its first failure, does the discovery and aborts (with the
// chain: carries out the chain's decision, and policy mend recovers every later failure). A
// failure of any other action before it aborts too. Not thread-safe: one per trial.
class DiscoveryHandler : public core::RecoveryHandler, public core::ExecutiveObserver {
 public:
  // `model` must outlive the handler; `rock_body` is the MJCF body of the action's object.
  // With `chain` (which must outlive the handler), MEND's whole chain also runs from the
  // failure state, after the direct MOA. With `bayes`, both use the probabilistic MOA.
  // `probes` (core/actions/outcome_probes.h, or any information-gathering action the
  // action's routines run) are read after the model's tests, each from the failure state.
  DiscoveryHandler(const recovery::OutcomeModel& model, std::string rock_body,
                   SnapshotWanted snapshot_wanted = {},
                   const recovery::OutcomeModels* chain = nullptr,
                   std::optional<recovery::BayesOptions> bayes = std::nullopt,
                   std::vector<std::string> probes = {});

  // RunTrial's world_ready.
  void SetWorld(sim::World* world, sim::ErrorSources* errors);

  core::RecoveryDecision Recover(core::RecoveryContext& context) override;
  void OnEvent(const core::TraceEvent& event) override;

  const DiscoveryObservation& observation() const { return observation_; }
  DiscoveryObservation& mutable_observation() { return observation_; }

 private:
  void Label();
  std::vector<TestValue> ReadEveryTest(core::RecoveryContext& context, const core::MoaInput& input,
                                       const core::ActionRoutines& routines,
                                       const PhysicsSnapshot& physics,
                                       const core::WorldModel& belief);
  // Information-gathering action `test` from the failure state, timed.
  TestValue ReadFromFailure(const std::string& test, core::RecoveryContext& context,
                            const core::MoaInput& input, const core::ActionRoutines& routines,
                            const PhysicsSnapshot& physics, const core::WorldModel& belief);

  const recovery::OutcomeModel& model_;
  std::string rock_body_;
  SnapshotWanted snapshot_wanted_;
  const recovery::OutcomeModels* chain_;
  std::optional<recovery::BayesOptions> bayes_;
  std::vector<std::string> probes_;
  std::unique_ptr<recovery::MendRecoveryHandler> mend_;  // the chain, once it ran
  sim::World* world_ = nullptr;
  sim::ErrorSources* errors_ = nullptr;
  int node_ = -1;  // the modelled action's node, once initiated
  sim::RockBefore before_;
  DiscoveryObservation observation_;
};

// A MoaValue from MEND's analysis.
MoaValue MoaValueOf(const recovery::OutcomeAnalysis& analysis);

// Runs policy mend's recovery (FRA, DECIDER, MOA) on `context` with `mend` and says what it
// concluded; `decision` (when given) receives the decision itself.
ChainValue RunChain(recovery::MendRecoveryHandler& mend, core::RecoveryContext& context,
                    core::RecoveryDecision* decision = nullptr);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_DISCOVERY_OUTCOME_DISCOVERY_HANDLER_H_
