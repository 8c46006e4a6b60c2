// A campaign's summary from its records: per policy the success rate with its Wilson 95%
// interval, human aid, false success, diagnosis and MOA accuracy and the means; per pair of
// policies the paired difference, its interval and the exact McNemar p-value; the MOA
// confusion matrix, the outcome and first-failure frequencies, and the sweep.
#ifndef MEND_TOOLS_CAMPAIGN_SUMMARY_CAMPAIGN_SUMMARY_H_
#define MEND_TOOLS_CAMPAIGN_SUMMARY_CAMPAIGN_SUMMARY_H_

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tools/campaign/config/campaign_config.h"

namespace mend::campaign {

// Builds summary.json one record at a time, so that memory is bounded by the policies and the
// counts' categories (statuses, outcomes, causes, triggers, sweep values), not by the records:
// a campaign of 10^6 trials is summarised as it is read.
//
// Records come in results.jsonl's order (the runner, --resume and --merge all write it): by
// trial, and within a trial by policy, so that the records of one trial are adjacent. The
// paired tables pair the records of the same trial; a trial is counted when its number differs
// from the previous record's. Out of that order, a trial whose records are not adjacent counts
// (and pairs) once per run of them.
class SummaryAccumulator {
 public:
  explicit SummaryAccumulator(const CampaignConfig& config);

  // Adds the next record. Throws nlohmann::json::exception when a key the summary reads has
  // the wrong type.
  void Add(const nlohmann::json& record);

  // summary.json of the records added so far (more may be added after).
  nlohmann::json Finish() const;

 private:
  // The counts and sums of one policy's records.
  struct PolicyTotals {
    int records = 0, successes = 0, human_aid = 0, false_success = 0, failed = 0;
    int recoverable = 0, recoverable_successes = 0;
    int diagnoses = 0, correct = 0, unknown_cause = 0, failures = 0;
    int moa_runs = 0, moa_right = 0, moa_unscored = 0;
    double actions = 0, vision = 0, info = 0, sim_time = 0;
    std::map<std::string, int> statuses;
    std::vector<std::pair<int, int>> sweep;  // per sweep value: trials, successes
  };
  // A pair's 2x2 table of paired outcomes.
  struct PairTable {
    int both = 0, a_only = 0, b_only = 0, neither = 0;
  };

  void AddToPolicy(const nlohmann::json& record, PolicyTotals* totals) const;
  void AddToConfusion(const nlohmann::json& record);
  void AddFirstFailure(const nlohmann::json& record);
  // Adds the current trial's outcomes to each pair's table in `tables`.
  void PairCurrentTrial(std::vector<PairTable>* tables) const;

  CampaignConfig config_;
  std::string moa_policy_;
  std::uint64_t records_ = 0, trials_ = 0;
  std::map<std::string, PolicyTotals> per_policy_;
  std::vector<PairTable> pairs_;  // (j, i) with i < j, in the order Finish lists them
  // the trial being read and the success of each policy's first record of it
  std::optional<int> trial_;
  std::map<std::string, bool> trial_success_;
  // MOA's confusion (moa_policy_), the first failures (the first policy)
  std::set<std::string> labels_;
  std::map<std::string, std::map<std::string, int>> confusion_;
  std::map<std::string, int> outcomes_, causes_, triggers_;
  int without_failure_ = 0;
};

// summary.json for `records` (results.jsonl, in (trial, policy) order) of `config`: a
// SummaryAccumulator fed every record.
nlohmann::json Summarise(const CampaignConfig& config, const std::vector<nlohmann::json>& records);

// The summary as a table for the terminal: one line per policy, then the paired differences
// of each policy against none.
std::string SummaryTable(const nlohmann::json& summary);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_SUMMARY_CAMPAIGN_SUMMARY_H_
