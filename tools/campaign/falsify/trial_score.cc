#include "tools/campaign/falsify/trial_score.h"

#include <algorithm>

namespace mend::campaign {
namespace {

double Clamp01(double v) {
  return std::clamp(v, 0.0, 1.0);
}

// How well a task that succeeded went beyond its goal, in [0, 1].
double Margin(const sim::TaskScore& truth, const std::string& goal_kind) {
  if (goal_kind == "collect") {
    return truth.station_tolerance > 0 ? Clamp01(1 - truth.station_offset / truth.station_tolerance)
                                       : 0;
  }
  return Clamp01((truth.rise - sim::kLiftedHeight) / (kReferenceRise - sim::kLiftedHeight));
}

// How far a task that failed is from its goal, in [0, 1].
double Distance(const sim::TaskScore& truth, const std::string& goal_kind) {
  if (goal_kind == "collect") {
    return 0.5 * Clamp01((truth.station_offset - truth.station_tolerance) / 0.1) +
           0.5 * (truth.resting && truth.released ? 0 : 1);
  }
  return 0.5 * Clamp01(1 - truth.rise / sim::kLiftedHeight) + 0.5 * (truth.held ? 0 : 1);
}

bool FirstFailureIsConstraint(const nlohmann::json& record, const core::KnowledgeBase& kb) {
  const nlohmann::json& failures = record.at("failures");
  if (failures.empty()) return false;
  for (const nlohmann::json& cause : failures.front().at("true_causes")) {
    if (IsConstraintCause(cause.get<std::string>(), kb)) return true;
  }
  return false;
}

}  // namespace

bool IsConstraintCause(const std::string& cause, const core::KnowledgeBase& kb) {
  const size_t at = cause.find('@');
  if (at == std::string::npos) return false;
  const core::ActionModel* model = kb.FindAction(cause.substr(at + 1));
  if (!model) return false;
  const std::string reason = cause.substr(0, at);
  for (const core::FailureReason* r : model->ReasonsOfKind(core::FailureKind::kConstraint)) {
    if (r->what.name == reason) return true;
  }
  return false;
}

TrialScore ScoreTrial(const nlohmann::json& record, const sim::TaskScore* truth, int budget,
                      const core::KnowledgeBase& kb, bool include_constraints) {
  TrialScore s;
  const bool scored = truth && truth->scored && !record.contains("error");
  const std::string kind =
      truth && truth->goal.find(" on ") != std::string::npos ? "collect" : "pickup";
  if (scored && record.at("success").get<bool>()) {
    int recoveries = 0;
    for (const nlohmann::json& f : record.at("failures")) {
      recoveries += f.at("decision") == "patched";
    }
    s.score = 0.5 * (1 - double(recoveries) / (budget + 1)) + 0.5 * Margin(*truth, kind);
    s.score = std::max(s.score, 1e-9);
  } else if (scored) {
    const bool aid = record.at("status") == "human_aid";
    s.score = -0.5 * std::max(Distance(*truth, kind), 0.01) - 0.5 * (aid ? 1 : 0);
  }
  s.failure = s.score < 0;
  s.constraint = s.failure && FirstFailureIsConstraint(record, kb);
  s.counterexample = s.failure && (include_constraints || !s.constraint);
  s.objective = s.failure && !s.counterexample ? 1.0 : s.score;
  return s;
}

}  // namespace mend::campaign
