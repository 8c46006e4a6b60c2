// The lines of DIR/falsify.jsonl (and of a shard's file, falsify_shards.h): one trial of the
// search each, with its trial index, iteration, latent world, score, objective, counterexample
// and constraint flags and its record. What checks a line read back, and writes lines out.
#ifndef MEND_TOOLS_CAMPAIGN_FALSIFY_FALSIFY_LINES_H_
#define MEND_TOOLS_CAMPAIGN_FALSIFY_FALSIFY_LINES_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/campaign/falsify/latent_world.h"

namespace mend::campaign {

// Empty when `line` has every field a trial of the search has, else what is wrong (for a
// message "FILE:LINE: ...").
std::string SearchLineProblem(const nlohmann::json& line);

// Whether `line`'s latent world is exactly `z`.
bool SameWorld(const nlohmann::json& line, const Latent& z, const LatentSpace& space);

// The lines, one JSON text per line.
std::string LinesText(const std::vector<nlohmann::json>& lines);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_FALSIFY_FALSIFY_LINES_H_
