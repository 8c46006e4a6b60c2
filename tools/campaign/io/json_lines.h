// Reading JSON Lines files (results.jsonl, timing.jsonl): one JSON record a line, each line
// nested at most kMaxJsonDepth deep, a torn last line told apart from a bad one.
#ifndef MEND_TOOLS_CAMPAIGN_IO_JSON_LINES_H_
#define MEND_TOOLS_CAMPAIGN_IO_JSON_LINES_H_

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "tools/campaign/io/usage_error.h"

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
// For files MEND wrote itself that stay small; results.jsonl is read with JsonLineReader.
std::vector<nlohmann::json> ReadJsonLines(const std::string& path, bool drop_torn);

// The most bytes one line may hold (a record of the standard campaign holds about 1.5 KB).
inline constexpr std::size_t kMaxJsonLineBytes = std::size_t{64} << 20;

// The UsageError of a JSON Lines reader: what() is "PATH:LINE: REASON" (or "PATH: REASON" about
// the whole file, line 0), path and reason escaped; line() and reason() keep them apart for
// callers that word their own messages (the report).
class JsonLineError : public UsageError {
 public:
  JsonLineError(const std::string& path, int line, const std::string& reason);
  int line() const { return line_; }
  const std::string& reason() const { return reason_; }

 private:
  int line_;
  std::string reason_;
};

// Reads a JSON Lines file one record at a time, so that memory is bounded by the longest line,
// not by the file (a campaign of 10^6 trials writes gigabytes). Lines are read as
// ParseJsonLines reads them: a leading byte-order mark and a CR before the newline ignored, a
// torn last line dropped when `drop_torn`, else JsonLineError "PATH:LINE: ...". A line of more
// than `max_line_bytes` bytes (its newline included) is refused as soon as that many are read.
class JsonLineReader {
 public:
  // Opens `path`, a regular file (a FIFO or device is refused without blocking), else throws
  // JsonLineError "PATH: cannot read the file: why" (as ReadJsonLines says it).
  JsonLineReader(const std::string& path, bool drop_torn,
                 std::size_t max_line_bytes = kMaxJsonLineBytes);
  ~JsonLineReader();
  JsonLineReader(const JsonLineReader&) = delete;
  JsonLineReader& operator=(const JsonLineReader&) = delete;

  // The next record, or false at the end of the file.
  bool Next(nlohmann::json* record);
  // The next line as text, without its newline, a CR before it and (line 1) a byte-order mark,
  // valid until the next call; a last line without its newline is returned too, with
  // `*complete` false (drop_torn does not apply). False at the end of the file.
  bool NextLine(std::string_view* line, bool* complete);
  // The line number of the line or record returned last (1-based).
  int line() const { return line_; }
  // The bytes of the complete lines read so far (where a torn last line starts, at the end).
  std::uint64_t complete_bytes() const { return complete_bytes_; }
  const std::string& path() const { return path_; }

 private:
  // Reads more of the file into block_; false at its end.
  bool Refill();

  std::string path_;
  bool drop_torn_;
  std::size_t max_line_bytes_;
  int fd_ = -1;
  std::vector<char> block_;
  std::size_t block_start_ = 0, block_end_ = 0;
  std::string text_;  // the line being read
  int line_ = 0;
  std::uint64_t complete_bytes_ = 0;
};

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_IO_JSON_LINES_H_
