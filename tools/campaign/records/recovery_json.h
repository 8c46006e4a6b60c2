// Recovery's record as JSON: failure trees, explanations and episodes: the keys of `mend run
// --json`, of a scenario's record and of a campaign's results.jsonl (tools/campaign/README.md).
#ifndef MEND_TOOLS_CAMPAIGN_RECORDS_RECOVERY_JSON_H_
#define MEND_TOOLS_CAMPAIGN_RECORDS_RECOVERY_JSON_H_

#include <nlohmann/json.hpp>
#include <vector>

#include "recovery/recovery_episode.h"

namespace mend::campaign {

// A chain, root first: [{"type", "reason", "action"}, ...].
nlohmann::json ExplanationToJson(const recovery::Explanation& explanation);

// {"failures": [...], "actions": [...], "links": [{"kind", "failure", "action"}],
// "eliminated": [...], "fra_rationale"}.
nlohmann::json FailureTreeToJson(const recovery::FailureTree& tree);

// One failure and what recovery did about it.
nlohmann::json EpisodeToJson(const recovery::RecoveryEpisode& episode);

// The multiple outcome analysis: {"model", "result", "identified", "remaining", "tests": [{"test",
// "kind", "value" (null: no reading), "detail", "eliminated", "remaining"}], "why"}.
nlohmann::json OutcomeAnalysisToJson(const recovery::OutcomeAnalysis& analysis);

// The summary keys from the last episode: "explanation" (null when none), "alternatives",
// "patch" (every action spliced in by any episode, in order) and "tree"; and from the first
// episode that ran multiple outcome analysis, "identified_outcome" (null when none) and
// "tests_run" (the test names, in order).
void AddRecoverySummary(const std::vector<recovery::RecoveryEpisode>& episodes,
                        nlohmann::json* record);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_RECORDS_RECOVERY_JSON_H_
