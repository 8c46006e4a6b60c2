// Reading JSON Lines files (results.jsonl, timing.jsonl): one JSON record a line, each line
// nested at most kMaxJsonDepth deep, a torn last line told apart from a bad one.
#ifndef MEND_TOOLS_CAMPAIGN_IO_JSON_LINES_H_
#define MEND_TOOLS_CAMPAIGN_IO_JSON_LINES_H_

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace mend::campaign {

// How deep a record may nest arrays and objects (nlohmann::json parses recursively).
inline constexpr int kMaxJsonDepth = 128;

// True when the arrays and objects of the JSON text `line` nest at most `max_depth` deep
// (brackets in strings do not count): check before nlohmann::json::parse, which recurses.
bool JsonNestsAtMost(std::string_view line, int max_depth = kMaxJsonDepth);

// Every complete line (ending in a newline) of `text`, read from `path`, as JSON. A CR before
// the newline and a leading byte-order mark are ignored. A last line without its newline is
// torn (a kill while writing) and is dropped when `drop_torn`; otherwise, and for any line that
// is not JSON or nests too deep, throws UsageError "PATH:LINE: what is wrong" (escaped).
std::vector<nlohmann::json> ParseJsonLines(std::string_view text, const std::string& path,
                                           bool drop_torn);

// ParseJsonLines of the file at `path` (core::ReadTextFile, at most kMaxRecordFileBytes).
std::vector<nlohmann::json> ReadJsonLines(const std::string& path, bool drop_torn);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_IO_JSON_LINES_H_
