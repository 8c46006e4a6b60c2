#include "tools/campaign/learning/outcome_learning.h"

#include <cstdio>
#include <stdexcept>

#include "recovery/outcome_model_writer.h"

namespace mend::campaign {
namespace {

std::string Fixed(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

// "31 of 37 true, 95% credible [0.696, 0.929]"
std::string CellText(const LearnedCell& cell) {
  return std::to_string(cell.posterior.true_count) + " of " + std::to_string(cell.posterior.n) +
         " true, " + std::to_string(static_cast<int>(kLearnedLevel * 100 + 0.5)) + "% credible [" +
         Fixed(cell.credible.lo) + ", " + Fixed(cell.credible.hi) + "]";
}

void RequireSameShape(const recovery::OutcomeModel& model, const DiscoveryTables& run) {
  std::vector<std::string> tests;
  for (const recovery::OutcomeTest& test : model.tests) tests.push_back(test.name);
  if (run.tests != tests || run.outcomes != model.outcomes) {
    throw std::invalid_argument(
        "LearnOutcomeModel: a discovery run was tabulated against another "
        "model than " +
        model.name);
  }
}

}  // namespace

int LearnedEntry(const BetaPosterior& posterior) {
  const Interval credible = posterior.Credible(kLearnedLevel);
  if (credible.lo >= kLearnedSure) return 1;
  if (credible.hi <= 1 - kLearnedSure) return -1;
  return 0;
}

LearnedModel LearnOutcomeModel(const recovery::OutcomeModel& model,
                               const std::vector<DiscoveryTables>& runs) {
  LearnedModel learned;
  learned.model = model;
  const std::size_t tests = model.tests.size(), outcomes = model.outcomes.size();
  std::vector<std::vector<EmpiricalCell>> pooled(tests, std::vector<EmpiricalCell>(outcomes));
  learned.outcome_counts.assign(outcomes, 0);
  for (const DiscoveryTables& run : runs) {
    RequireSameShape(model, run);
    for (std::size_t t = 0; t < tests; ++t) {
      for (std::size_t o = 0; o < outcomes; ++o) {
        pooled[t][o].true_count += run.empirical[t][o].true_count;
        pooled[t][o].n += run.empirical[t][o].n;
      }
    }
    for (std::size_t o = 0; o < outcomes; ++o) {
      const auto it = run.frequencies.find(model.outcomes[o]);
      if (it != run.frequencies.end()) learned.outcome_counts[o] += it->second;
    }
    learned.failures += run.all_cases;
  }
  learned.cells.assign(tests, std::vector<LearnedCell>(outcomes));
  for (std::size_t t = 0; t < tests; ++t) {
    for (std::size_t o = 0; o < outcomes; ++o) {
      LearnedCell& cell = learned.cells[t][o];
      cell.posterior = JeffreysPosterior(pooled[t][o].true_count, pooled[t][o].n);
      cell.credible = cell.posterior.Credible(kLearnedLevel);
      cell.entry = LearnedEntry(cell.posterior);
      cell.shipped = model.tests[t].entries[o];
      learned.model.tests[t].entries[o] = cell.entry;
    }
    learned.model.tests[t].readings.clear();
    for (std::size_t o = 0; o < outcomes; ++o) {
      learned.model.tests[t].readings.push_back({pooled[t][o].true_count, pooled[t][o].n});
    }
  }
  learned.model.frequencies = learned.outcome_counts;
  learned.model.anomaly_threshold.reset();
  return learned;
}

std::vector<std::string> LearnedDiff(const LearnedModel& learned) {
  std::vector<std::string> lines;
  const recovery::OutcomeModel& model = learned.model;
  for (std::size_t t = 0; t < model.tests.size(); ++t) {
    for (std::size_t o = 0; o < model.outcomes.size(); ++o) {
      const LearnedCell& cell = learned.cells[t][o];
      if (cell.entry == cell.shipped) continue;
      lines.push_back(model.tests[t].name + " on " + model.outcomes[o] + ": " +
                      std::to_string(cell.shipped) + " -> " + std::to_string(cell.entry) + " (" +
                      CellText(cell) + ")");
    }
  }
  return lines;
}

std::string LearnedModelText(const LearnedModel& learned, const std::vector<std::string>& header,
                             const std::vector<std::string>& threshold_notes) {
  recovery::OutcomeModelNotes notes;
  notes.header = header;
  notes.frequencies = {
      "How many of the training failures each outcome was (the probabilistic "
      "MOA's prior);",
      "each READINGS row: its test read true in k of the n failures of each "
      "outcome."};
  notes.anomaly_threshold = threshold_notes;
  const recovery::OutcomeModel& model = learned.model;
  for (std::size_t t = 0; t < model.tests.size(); ++t) {
    std::vector<std::string> lines = {model.tests[t].name + ":"};
    std::string shipped = "  shipped row:";
    for (std::size_t o = 0; o < model.outcomes.size(); ++o) {
      const LearnedCell& cell = learned.cells[t][o];
      lines.push_back("  " + model.outcomes[o] + " " + CellText(cell) + " -> " +
                      std::to_string(cell.entry));
      shipped += " " + std::to_string(cell.shipped);
    }
    lines.push_back(shipped);
    notes.test_comments.push_back(lines);
  }
  return recovery::OutcomeModelText(model, notes);
}

}  // namespace mend::campaign
