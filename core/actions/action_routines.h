// The procedural component of an action (thesis 3.4, Fig 3.6): its INITIATE-, INTERPRET-,
// FINISH-UP-, FRA- and MOA-ROUTINEs. One subclass per JPL action, one file each.
#ifndef MEND_CORE_ACTIONS_ACTION_ROUTINES_H_
#define MEND_CORE_ACTIONS_ACTION_ROUTINES_H_

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/actions/action_tuning.h"
#include "core/actions/information_gatherer.h"
#include "core/actions/primitive.h"
#include "core/kb/knowledge_base.h"
#include "core/plan/instantiate.h"
#include "core/trace/trace_node.h"
#include "core/world/world_model.h"

namespace mend::core {

//----------------------------------------------------------------------------------------------
// INITIATE

// What a check of belief concludes (thesis 3.3, 3.5): true, false, or true as far as can be
// told but not verified (marked UNVERIFIED in the trace).
enum class Verdict { kTrue, kFalse, kUnverified };

// "TRUE", "FALSE", "UNVERIFIED".
std::string_view VerdictName(Verdict verdict);

// A precondition, constraint or needed information of an action, instantiated for a call.
struct Condition {
  FailureKind kind = FailureKind::kPrecondition;
  Proposition what;
};

struct Judgement {
  Verdict verdict = Verdict::kUnverified;
  std::string why;  // the feedback or belief behind it, for the trace
};

struct ConditionCheck {
  Condition condition;
  Judgement judgement;
};

struct InitiateResult {
  std::optional<std::string> parameter_error;  // e.g. "STATION9 is not a known station"
  std::vector<ConditionCheck> checks;          // one per declared condition, in kb order
};

//----------------------------------------------------------------------------------------------
// INTERPRET, FINISH-UP

struct Interpretation {
  std::vector<Primitive> primitives;  // sent in order; the first failure stops the action
  std::optional<std::string> error;   // the action cannot be turned into primitives
};

struct FinishUpResult {
  std::optional<std::string> failed_postcondition;  // e.g. "IN-HAND(ROCK1)"
  std::string detail;

  // True when every completion condition held; Ok() and Failed(...) build the two cases.
  bool ok() const { return !failed_postcondition.has_value(); }
  static FinishUpResult Ok() { return {}; }
  static FinishUpResult Failed(std::string condition, std::string detail) {
    return {std::move(condition), std::move(detail)};
  }
};

//----------------------------------------------------------------------------------------------
// FRA and MOA routines: plain data for recovery/ to consume (design.md section 2).

struct FailureReasonRef {
  FailureKind kind = FailureKind::kOperational;
  Proposition what;
};

struct AnalysisInput {
  const ActionCall& call;
  const NodeFailure& failure;
  const std::vector<PrimitiveReply>& replies;  // feedback of the failed node's primitives
  const WorldModel& world;
};

struct FraResult {
  bool implemented = false;                // false: "FRA-ROUTINE not implemented yet"
  std::vector<FailureReasonRef> possible;  // reasons the manifestation leaves possible
  std::vector<FailureReasonRef> unlikely;  // possible but unlikely (Fig 4.4's comments)
  std::string rationale;
};

// MOA-ROUTINE (thesis 5.2): how an action reads the tests of its outcome models (the models
// themselves are data: recovery/outcome_model.h). Every test reads belief and feedback only.
struct MoaInput {
  const ActionCall& call;
  const std::vector<PrimitiveReply>& replies;  // feedback of the failed node's primitives
  const HandFrame& failure_hand;               // the hand at the failure (5.2.4)
  const NodeFailure& failure;
  // Each information-gathering action first puts the hand back where the failure left it
  // (fingers open), so that its reading does not depend on the tests run before it (the
  // probabilistic MOA, whose likelihoods were measured from the failure state).
  bool from_failure_hand = false;
  // The fingers' separation at the failure (m), which that return restores; negative: unknown
  // (the separation is left as it is).
  double failure_separation = -1;
};

// One test's result.
struct TestReading {
  enum class Status {
    kRead,         // `value` holds the test's answer
    kUnknownTest,  // this action does not implement a test of that name
    kNoReading,    // the test could not be carried out (e.g. the EYE did not find the object)
  };
  Status status = Status::kUnknownTest;
  bool value = false;
  std::string detail;  // the numbers behind it, for the trace and the report

  static TestReading Read(bool value, std::string detail) {
    return {Status::kRead, value, std::move(detail)};
  }
  static TestReading Unknown(std::string_view test) {
    return {Status::kUnknownTest, false, "no test " + std::string(test) + " for this action"};
  }
  static TestReading NoReading(std::string detail) {
    return {Status::kNoReading, false, std::move(detail)};
  }
};

//----------------------------------------------------------------------------------------------

// The type of an action parameter, checked by INITIATE (3.4: "check parameter types").
enum class ParamKind { kObject, kStation, kFrame };

class ActionRoutines {
 public:
  ActionRoutines(std::string name, std::vector<ParamKind> params, const ActionTuning& tuning);
  virtual ~ActionRoutines() = default;

  // The action's name, as in the knowledge base.
  const std::string& name() const { return name_; }
  const std::vector<ParamKind>& param_kinds() const { return params_; }

  // INITIATE-ROUTINE: parameter types, then a judgement of each `declared` condition (the
  // kb's PRECONDITION, CONSTRAINT and NEEDED triples, instantiated) against `world`.
  InitiateResult Initiate(const ActionCall& call, const std::vector<Condition>& declared,
                          const WorldModel& world) const;

  // INTERPRET-ROUTINE: the primitives that carry out `call` in the current `world`.
  virtual Interpretation Interpret(const ActionCall& call, const WorldModel& world) const = 0;

  // The most MOVETOs INTERPRET sends for one call: a campaign's servo injection hits one of
  // them (its `motion`, 0 .. MaxMoves() - 1). 0 for the actions that send none (the SEPARATE
  // specialisations, the EYE's).
  virtual int MaxMoves() const { return 0; }

  // FINISH-UP-ROUTINE: checks completion conditions against the `replies` of the primitives
  // and updates `world` (the hand descriptor is already updated from each ARM reply). The
  // default checks nothing beyond the primitives' own completion messages.
  virtual FinishUpResult FinishUp(const ActionCall& call,
                                  const std::vector<PrimitiveReply>& replies,
                                  WorldModel* world) const;

  // FRA-ROUTINE slot (thesis 4.5, Fig 4.4): not implemented yet in core.
  virtual FraResult Fra(const AnalysisInput& input) const;

  // MOA-ROUTINE, feedback half (Fig 5.4, 5.5): the value of feedback test `test` after the
  // failure, from the replies and `world` (belief). The default knows no test.
  virtual TestReading ReadFeedbackTest(std::string_view test, const MoaInput& input,
                                       const WorldModel& world) const;

  // MOA-ROUTINE, information-gathering half (Fig 5.6): runs test `test` as primitives sent
  // through `gatherer` (the executive's ACQUIRE state, which updates the hand in `world`) and
  // reads its answer; it may also correct belief it measured (an object's location from a
  // bump). The default knows no test.
  virtual TestReading RunInformationTest(std::string_view test, const MoaInput& input,
                                         InformationGatherer& gatherer, WorldModel* world) const;

 protected:
  // How this action judges one of its conditions; the default, for a condition no check is
  // programmed for, is UNVERIFIED.
  virtual Judgement CheckCondition(const Condition& condition, const ActionCall& call,
                                   const WorldModel& world) const;

  const ActionTuning& tuning() const { return tuning_; }

 private:
  std::optional<std::string> CheckParameters(const ActionCall& call, const WorldModel& world) const;

  std::string name_;
  std::vector<ParamKind> params_;
  ActionTuning tuning_;
};

// The argument at `index` of `call`, or "" when missing.
const std::string& Arg(const ActionCall& call, std::size_t index);

// FINISH-UP of the EYE actions: enters the last reply's descriptor of the call's object into
// `world`, LOCATION provided by action `by`.
FinishUpResult RecordLocateReply(const ActionCall& call, const std::vector<PrimitiveReply>& replies,
                                 const std::string& by, WorldModel* world);

// The last reply of `replies`, or null.
const PrimitiveReply* LastReply(const std::vector<PrimitiveReply>& replies);

}  // namespace mend::core

#endif  // MEND_CORE_ACTIONS_ACTION_ROUTINES_H_
