// Provenance: which build and which model files produced a set of records. A campaign
// directory keeps it in provenance.json, summary.json and discovery.json carry it, and
// --resume refuses a directory another build or model made. Hashes are FNV-1a (64 bit) of the
// files' bytes and names, so the same build and files give the same text on any machine.
#ifndef MEND_TOOLS_CAMPAIGN_RUNNER_PROVENANCE_H_
#define MEND_TOOLS_CAMPAIGN_RUNNER_PROVENANCE_H_

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "tools/campaign/config/campaign_config.h"

namespace mend::campaign {

// FNV-1a, 64 bit, continued from `hash`.
uint64_t Fnv1a(std::string_view bytes, uint64_t hash = 0xcbf29ce484222325ull);

// The hash, as 16 hex digits, of the regular files under each of `roots` (a file or a directory,
// recursively; in name order), each file's path relative to `base` hashed before its bytes.
// A missing root hashes as its name alone.
std::string HashFiles(const std::vector<std::filesystem::path>& roots,
                      const std::filesystem::path& base);

// {"mend": version, "mujoco": "2.2.2", "compiler": "...", "knowledge": hash of
// core/knowledge/actions.kb and plans/, "outcome_models": hash of core/knowledge/outcomes/,
// "scene": hash of mjcf/ and of `scene` (the scene file a campaign names; empty: none)}.
nlohmann::json Provenance(const std::filesystem::path& data_dir, const std::string& scene = "");

// The provenance of a campaign of `config` run with the data under `data_dir`; with a
// campaign.outcome_model, also "outcome_model_file": the hash of that file (and its name).
nlohmann::json CampaignProvenance(const CampaignConfig& config, const std::string& data_dir);

// dir/provenance.json as written by a campaign; null when the file is missing or unreadable,
// a discarded value when it is not JSON.
nlohmann::json ReadProvenance(const std::string& dir);

// The first key where `found` differs from `expected`, as "KEY: FOUND here, EXPECTED now";
// empty when they agree.
std::string ProvenanceDifference(const nlohmann::json& found, const nlohmann::json& expected);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_RUNNER_PROVENANCE_H_
