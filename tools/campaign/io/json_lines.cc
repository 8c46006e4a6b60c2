#include "tools/campaign/io/json_lines.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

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

// Line `number` of `path` (without its newline and CR) as JSON.
nlohmann::json ParseLine(std::string_view line, const std::string& path, int number) {
  if (!JsonNestsAtMost(line)) {
    throw LineError(path, number,
                    "not a JSON record (arrays and objects nest more than " +
                        std::to_string(kMaxJsonDepth) + " deep)");
  }
  try {
    return nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    throw LineError(path, number, std::string("not a JSON record (") + e.what() + ")");
  }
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
    lines.push_back(ParseLine(line, path, number));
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

JsonLineReader::JsonLineReader(const std::string& path, bool drop_torn)
    : path_(path), drop_torn_(drop_torn) {
  const std::string reason = core::NotRegularFileReason(path);
  if (!reason.empty()) throw UsageError(core::EscapeControlBytes(path) + ": " + reason);
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  struct stat st;
  if (fd < 0 || ::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const std::string why = fd < 0 ? std::strerror(errno) : "not a regular file";
    if (fd >= 0) ::close(fd);
    throw UsageError(core::EscapeControlBytes(path) + ": cannot read it: " + why);
  }
  file_ = ::fdopen(fd, "rb");
  if (!file_) {
    ::close(fd);
    throw UsageError(core::EscapeControlBytes(path) + ": cannot read it: " + std::strerror(errno));
  }
}

JsonLineReader::~JsonLineReader() {
  if (file_) std::fclose(file_);
  std::free(buffer_);
}

bool JsonLineReader::Next(nlohmann::json* record) {
  const ssize_t read = ::getline(&buffer_, &capacity_, file_);
  if (read <= 0) {
    if (std::ferror(file_)) {
      throw UsageError(core::EscapeControlBytes(path_) + ": read failed: " + std::strerror(errno));
    }
    return false;
  }
  ++line_;
  std::string_view line(buffer_, static_cast<std::size_t>(read));
  if (line.size() > kMaxJsonLineBytes) {
    throw LineError(path_, line_,
                    "the line is longer than " + std::to_string(kMaxJsonLineBytes) + " bytes");
  }
  if (line.back() != '\n') {
    if (drop_torn_) return false;
    throw LineError(path_, line_, "the last line is incomplete");
  }
  complete_bytes_ += line.size();
  line.remove_suffix(1);
  if (line_ == 1 && line.substr(0, 3) == "\xef\xbb\xbf") line.remove_prefix(3);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  *record = ParseLine(line, path_, line_);
  return true;
}

}  // namespace mend::campaign
