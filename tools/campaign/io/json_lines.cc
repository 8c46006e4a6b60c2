#include "tools/campaign/io/json_lines.h"

#include "core/diagnostic.h"
#include "core/text_file.h"
#include "tools/campaign/io/usage_error.h"

namespace mend::campaign {

bool JsonNestsAtMost(std::string_view line, int max_depth) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_string) {
      if (c == '\\') ++i;
      if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return false;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return true;
}

namespace {

// The error about line `line` of `path`, printed after "mend: error: ": escaped and cut, for
// it may quote the file.
UsageError LineError(const std::string& path, int line, const std::string& message) {
  return UsageError(core::EscapeControlBytes(path) + ":" + std::to_string(line) + ": " +
                    core::EscapeInput(message, core::kMaxMessageBytes));
}

}  // namespace

std::vector<nlohmann::json> ParseJsonLines(std::string_view text, const std::string& path,
                                           bool drop_torn) {
  std::vector<nlohmann::json> lines;
  std::size_t start = text.substr(0, 3) == "\xef\xbb\xbf" ? 3 : 0;
  int number = 0;
  while (start < text.size()) {
    ++number;
    const std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      if (drop_torn) break;
      throw LineError(path, number, "the last line is incomplete");
    }
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!JsonNestsAtMost(line)) {
      throw LineError(path, number,
                      "not a JSON record (arrays and objects nest more than " +
                          std::to_string(kMaxJsonDepth) + " deep)");
    }
    try {
      lines.push_back(nlohmann::json::parse(line));
    } catch (const nlohmann::json::exception& e) {
      throw LineError(path, number, std::string("not a JSON record (") + e.what() + ")");
    }
    start = end + 1;
  }
  return lines;
}

std::vector<nlohmann::json> ReadJsonLines(const std::string& path, bool drop_torn) {
  core::Parsed<std::string> text =
      core::ReadTextFile(path, core::kMaxRecordFileBytes, core::TextMode::kBytes);
  if (!text.ok()) throw UsageError(path + ": " + text.diagnostics.front().message);
  return ParseJsonLines(*text.value, path, drop_torn);
}

}  // namespace mend::campaign
