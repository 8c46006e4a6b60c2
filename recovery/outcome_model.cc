#include "recovery/outcome_model.h"

#include <algorithm>

namespace mend::recovery {
namespace {

int IndexOf(const std::vector<std::string>& names, std::string_view name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

}  // namespace

int OutcomeModel::OutcomeIndex(std::string_view outcome) const {
  return IndexOf(outcomes, outcome);
}

int OutcomeModel::TestIndex(std::string_view test) const {
  for (std::size_t i = 0; i < tests.size(); ++i) {
    if (tests[i].name == test) return static_cast<int>(i);
  }
  return -1;
}

std::string RecoveryKey(const OutcomeRecovery& recovery) {
  if (recovery.human_aid) return std::string(kHumanAidRecovery);
  std::string key;
  for (const core::Step& step : recovery.steps) {
    key += step.name + "(";
    for (const std::string& arg : step.args) key += arg + " ";
    key += ");";
  }
  return key;
}

const OutcomeRecovery* OutcomeModel::RecoveryOf(std::string_view outcome) const {
  for (const OutcomeRecovery& recovery : recoveries) {
    if (recovery.outcome == outcome) return &recovery;
  }
  return nullptr;
}

TestMatrix OutcomeModel::Matrix() const {
  TestMatrix matrix;
  matrix.outcomes = outcomes;
  for (const OutcomeTest& test : tests) {
    matrix.tests.push_back(test.name);
    matrix.entries.push_back(test.entries);
    matrix.costs.push_back(test.kind == OutcomeTest::Kind::kAcquire ? test.cost
                                                                    : kFeedbackMatrixCost);
  }
  matrix.priors.assign(outcomes.size(), 1.0);
  matrix.has_costs = true;
  matrix.has_priors = false;
  return matrix;
}

const OutcomeModel* OutcomeModels::Find(std::string_view action, std::string_view reason) const {
  const OutcomeModel* fallback = nullptr;
  for (const OutcomeModel& model : models) {
    if (model.action != action) continue;
    if (!reason.empty() && IndexOf(model.applies_to, reason) >= 0) return &model;
    if (model.applies_to.empty() && fallback == nullptr) fallback = &model;
  }
  return fallback;
}

const OutcomeModel* OutcomeModels::FindByName(std::string_view name) const {
  for (const OutcomeModel& model : models) {
    if (model.name == name) return &model;
  }
  return nullptr;
}

}  // namespace mend::recovery
