#include "recovery/outcome_model_writer.h"

#include <cstdio>
#include <string>

namespace mend::recovery {
namespace {

// `words`, each after a space.
std::string Joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += " " + word;
  return text;
}

// `words` between parentheses, e.g. "(rock FAILURE-HAND)".
std::string Listed(const std::vector<std::string>& words) {
  const std::string joined = Joined(words);
  return "(" + (joined.empty() ? joined : joined.substr(1)) + ")";
}

// The shortest decimal that reads back as `cost`, without an exponent where one is not
// needed ("10", not "1e+01").
std::string CostText(double cost) {
  std::string shortest;
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, cost);
    if (std::stod(text) != cost) continue;
    if (std::string(text).find('e') == std::string::npos) return text;
    if (shortest.empty()) shortest = text;
  }
  return shortest;
}

std::string Comments(const std::vector<std::string>& lines, const std::string& indent) {
  std::string text;
  for (const std::string& line : lines) text += indent + (line.empty() ? ";" : "; " + line) + "\n";
  return text;
}

}  // namespace

std::string OutcomeModelText(const OutcomeModel& model, const OutcomeModelNotes& notes) {
  // each clause: the comment lines above it, then its line
  std::vector<std::pair<std::string, std::string>> clauses;
  clauses.push_back({"", "(ACTION " + model.action + " " + Listed(model.params) + ")"});
  if (!model.applies_to.empty())
    clauses.push_back({"", "(APPLIES-TO" + Joined(model.applies_to) + ")"});
  clauses.push_back({"", "(OUTCOMES" + Joined(model.outcomes) + ")"});
  for (std::size_t i = 0; i < model.tests.size(); ++i) {
    const OutcomeTest& test = model.tests[i];
    const bool acquire = test.kind == OutcomeTest::Kind::kAcquire;
    std::string line = std::string(acquire ? "(ACQUIRE " : "(FEEDBACK ") + test.name;
    if (acquire) line += " " + CostText(test.cost);
    for (const int entry : test.entries) line += " " + std::to_string(entry);
    const std::string comments =
        i < notes.test_comments.size() ? Comments(notes.test_comments[i], "  ") : "";
    clauses.push_back({comments, line + ")"});
    if (!test.readings.empty()) {
      std::string counts = "(READINGS " + test.name;
      for (const ReadingCount& count : test.readings) {
        counts += " " + std::to_string(count.true_count) + "/" + std::to_string(count.count);
      }
      clauses.push_back({"", counts + ")"});
    }
  }
  for (const AcquireRule& rule : model.rules) {
    clauses.push_back({"", "(ACQUIRE-WHEN " + rule.test + Joined(rule.if_any) + ")"});
  }
  for (const OutcomeRecovery& recovery : model.recoveries) {
    std::string line = "(RECOVERY " + recovery.outcome;
    if (recovery.human_aid) {
      line += " " + std::string(kHumanAidRecovery);
    } else if (recovery.steps.empty()) {
      line += " " + std::string(core::kNullPlan);
    }
    for (const core::Step& step : recovery.steps) {
      line += " " + step.name;
      if (!step.args.empty()) line += " " + Listed(step.args);
    }
    clauses.push_back({"", line + ")"});
  }
  if (!model.frequencies.empty()) {
    std::string line = "(FREQUENCIES";
    for (const int n : model.frequencies) line += " " + std::to_string(n);
    clauses.push_back({Comments(notes.frequencies, "  "), line + ")"});
  }
  if (model.anomaly_threshold) {
    clauses.push_back({Comments(notes.anomaly_threshold, "  "),
                       "(ANOMALY-THRESHOLD " + CostText(*model.anomaly_threshold) + ")"});
  }
  if (!model.anomaly_thresholds.empty()) {
    std::string line = "(ANOMALY-THRESHOLDS";
    for (const std::optional<double>& x : model.anomaly_thresholds) {
      line += " " + (x ? CostText(*x) : std::string("NONE"));
    }
    clauses.push_back({Comments(notes.anomaly_threshold, "  "), line + ")"});
  }
  std::string text = Comments(notes.header, "") + "(OUTCOME-MODEL " + model.name;
  for (const auto& [comments, line] : clauses) text += "\n" + comments + "  " + line;
  return text + ")\n";
}

}  // namespace mend::recovery
