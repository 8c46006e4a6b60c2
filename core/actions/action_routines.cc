#include "core/actions/action_routines.h"

namespace mend::core {

std::string_view VerdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::kTrue:
      return "TRUE";
    case Verdict::kFalse:
      return "FALSE";
    case Verdict::kUnverified:
      return "UNVERIFIED";
  }
  return "UNVERIFIED";
}

ActionRoutines::ActionRoutines(std::string name, std::vector<ParamKind> params,
                               const ActionTuning& tuning)
    : name_(std::move(name)), params_(std::move(params)), tuning_(tuning) {}

InitiateResult ActionRoutines::Initiate(const ActionCall& call,
                                        const std::vector<Condition>& declared,
                                        const WorldModel& world) const {
  InitiateResult result;
  result.parameter_error = CheckParameters(call, world);
  if (result.parameter_error) return result;
  for (const Condition& condition : declared) {
    result.checks.push_back(ConditionCheck{condition, CheckCondition(condition, call, world)});
  }
  return result;
}

Judgement ActionRoutines::CheckCondition(const Condition& condition, const ActionCall& /*call*/,
                                         const WorldModel& /*world*/) const {
  return Judgement{Verdict::kUnverified,
                   "no check of " + ToString(condition.what) + " is programmed for " + name_};
}

FinishUpResult ActionRoutines::FinishUp(const ActionCall& /*call*/,
                                        const std::vector<PrimitiveReply>& /*replies*/,
                                        WorldModel* /*world*/) const {
  return FinishUpResult::Ok();
}

FraResult ActionRoutines::Fra(const AnalysisInput& /*input*/) const {
  FraResult result;
  result.rationale = "FRA-ROUTINE of " + name_ + " not implemented yet";
  return result;
}

TestReading ActionRoutines::ReadFeedbackTest(std::string_view test, const MoaInput& /*input*/,
                                             const WorldModel& /*world*/) const {
  return TestReading::Unknown(test);
}

TestReading ActionRoutines::RunInformationTest(std::string_view test, const MoaInput& /*input*/,
                                               InformationGatherer& /*gatherer*/,
                                               WorldModel* /*world*/) const {
  return TestReading::Unknown(test);
}

std::optional<std::string> ActionRoutines::CheckParameters(const ActionCall& call,
                                                           const WorldModel& world) const {
  if (call.args.size() != params_.size()) {
    return name_ + " takes " + std::to_string(params_.size()) + " argument(s), got " +
           std::to_string(call.args.size());
  }
  for (std::size_t i = 0; i < params_.size(); ++i) {
    const std::string& arg = call.args[i];
    if (params_[i] == ParamKind::kStation && world.FindStation(arg) == nullptr) {
      return arg + " is not a known station";
    }
    if (params_[i] == ParamKind::kFrame && world.FindFrame(arg) == nullptr) {
      return arg + " is not a known frame";
    }
    if (params_[i] == ParamKind::kObject &&
        (world.FindStation(arg) != nullptr || world.FindFrame(arg) != nullptr)) {
      return arg + " names a station or frame, not an object";
    }
  }
  return std::nullopt;
}

const std::string& Arg(const ActionCall& call, std::size_t index) {
  static const std::string kNone;
  return index < call.args.size() ? call.args[index] : kNone;
}

FinishUpResult RecordLocateReply(const ActionCall& call, const std::vector<PrimitiveReply>& replies,
                                 const std::string& by, WorldModel* world) {
  const PrimitiveReply* reply = LastReply(replies);
  if (reply == nullptr || reply->eye.completion != Completion::kCompleted) {
    return FinishUpResult::Failed("LOCATION(" + Arg(call, 0) + ")", "no descriptor from the EYE");
  }
  world->RecordLocation(Arg(call, 0), reply->eye, by);
  return FinishUpResult::Ok();
}

const PrimitiveReply* LastReply(const std::vector<PrimitiveReply>& replies) {
  return replies.empty() ? nullptr : &replies.back();
}

}  // namespace mend::core
