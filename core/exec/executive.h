// MEND's executive (thesis 3.2, Fig 3.3 and 3.4): PLAN-INITIATOR builds the execution trace;
// for each node ACTION-INITIATOR checks preconditions (achieving false ones first, marking
// unverifiable ones UNVERIFIED), ACTION-INTERPRETER sends primitives and MEND waits in
// EXECUTE, ACTION-COMPLETOR runs FINISH-UP; failures go to the RecoveryHandler; PLAN-COMPLETOR
// returns MEND to IDLE.
#ifndef MEND_CORE_EXEC_EXECUTIVE_H_
#define MEND_CORE_EXEC_EXECUTIVE_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/actions/action_library.h"
#include "core/diagnostic.h"
#include "core/exec/activity.h"
#include "core/exec/recovery_handler.h"
#include "core/exec/trace_event.h"
#include "core/knowledge_loader.h"
#include "core/operative/arm_unit.h"
#include "core/operative/eye_unit.h"
#include "core/trace/execution_trace.h"
#include "core/world/world_model.h"

namespace mend::core {

struct ExecutiveOptions {
  // Nodes executed (including inserted and recovery nodes) before the run is aborted: a
  // guard against recovery that never converges.
  int max_node_executions = 200;
};

// What to run: a plan (or a single action) with constant arguments, and the stations and
// frames the world model starts with (objects come from LOCATE).
// What MEND learnt about an object in earlier tasks (thesis 4.6.2: "the rock had been
// previously picked up indicating that it is both GRASPABLE and MOVABLE"). No location: that
// still comes from LOCATE.
struct PriorObjectKnowledge {
  std::string object;
  bool graspable = false;  // it has been held before
  bool movable = false;    // it has been carried before
};

struct PlanRequest {
  std::string plan;
  std::vector<std::string> args;
  std::vector<StationDescriptor> stations;
  std::vector<FrameDescriptor> frames;
  std::vector<PriorObjectKnowledge> prior;
};

enum class RunStatus {
  kAchieved,  // every node completed
  kAborted,   // recovery gave up, or none was installed: human aid (CLI exit 3)
  kBadInput,  // the request could not be instantiated (CLI exit 2)
};

// "ACHIEVED", "ABORTED", "BAD-INPUT".
std::string_view RunStatusName(RunStatus status);

struct RunResult {
  RunStatus status = RunStatus::kBadInput;
  std::vector<Diagnostic> diagnostics;  // kBadInput: why
  std::string report;                   // one paragraph: achieved, or why aborted
  std::optional<int> failed_node;       // the node whose failure ended the run
  int nodes_executed = 0;               // ACTION-INITIATOR entries, inserted nodes included
  int primitives_sent = 0;              // to the ARM and the EYE, ACQUIRE included
};

class Executive : private InformationGatherer {
 public:
  // Borrows everything; all must outlive the executive. `knowledge` and `actions` are
  // read-only; `arm` and `eye` are the operative modules; `recovery` takes over on failure.
  Executive(const Knowledge& knowledge, const ActionLibrary& actions, ArmUnit& arm, EyeUnit& eye,
            RecoveryHandler& recovery, ExecutiveOptions options = {});

  // Adds an observer of every trace event (not owned; must outlive the runs).
  void AddObserver(ExecutiveObserver* observer) { observers_.push_back(observer); }

  // Runs `request` from IDLE to IDLE. The world model is reset to the request's stations and
  // frames and the hand as the ARM senses it; the trace is rebuilt.
  RunResult Run(const PlanRequest& request);

  // The execution trace of the last run, as it ended (nodes, statuses, UNVERIFIED marks).
  const ExecutionTrace& trace() const { return trace_; }

  // The world model as the last run left it.
  const WorldModel& world() const { return world_; }

  // What MEND is doing now: IDLE between runs.
  Activity activity() const { return activity_; }

 private:
  enum class Flow { kContinue, kStop };
  enum class Initiation { kProceed, kInserted, kFailed };

  bool InitiatePlan(const PlanRequest& request, RunResult* result);
  Flow RunNode(int id, RunResult* result);
  Initiation InitiateNode(int id, NodeFailure* failure);
  Initiation AchieveFirst(int id, const ConditionCheck& check, NodeFailure* failure);
  std::optional<NodeFailure> InterpretNode(int id, std::vector<PrimitiveReply>* replies);
  std::optional<NodeFailure> CompleteNode(int id, const std::vector<PrimitiveReply>& replies);
  Flow HandleFailure(int id, const NodeFailure& failure, const std::vector<PrimitiveReply>& replies,
                     RunResult* result);
  void CompletePlan(RunResult* result);

  PrimitiveReply Send(const Primitive& primitive, int node, Activity waiting);
  PrimitiveReply Acquire(const Primitive& primitive) override;
  void Transition(Activity to, int node = -1, std::string text = "");
  void Emit(EventKind kind, int node, std::string text);
  void Notify(EventKind kind, Activity from, int node, std::string text);
  std::string WorldSummary(const ActionCall& call) const;

  const Knowledge& knowledge_;
  const ActionLibrary& actions_;
  ArmUnit& arm_;
  EyeUnit& eye_;
  RecoveryHandler& recovery_;
  ExecutiveOptions options_;
  std::vector<ExecutiveObserver*> observers_;
  ExecutionTrace trace_;
  WorldModel world_;
  Activity activity_ = Activity::kIdle;
  int primitives_sent_ = 0;
  int recovering_node_ = -1;  // the failed node while the RecoveryHandler runs
};

}  // namespace mend::core

#endif  // MEND_CORE_EXEC_EXECUTIVE_H_
