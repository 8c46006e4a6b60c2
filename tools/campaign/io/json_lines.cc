#include "tools/campaign/io/json_lines.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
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

// Line `number` of `path` (without its newline and CR) as JSON.
nlohmann::json ParseLine(std::string_view line, const std::string& path, int number) {
  if (!JsonNestsAtMost(line)) {
    throw JsonLineError(path, number,
                        "not a JSON record (arrays and objects nest more than " +
                            std::to_string(kMaxJsonDepth) + " deep)");
  }
  try {
    return nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    throw JsonLineError(path, number, std::string("not a JSON record (") + e.what() + ")");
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
      throw JsonLineError(path, number, "the last line is incomplete");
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

// The message is printed after "mend: error: ": escaped and cut, for it may quote the file.
JsonLineError::JsonLineError(const std::string& path, int line, const std::string& reason)
    : UsageError(core::EscapeControlBytes(path) + (line > 0 ? ":" + std::to_string(line) : "") +
                 ": " + core::EscapeInput(reason, core::kMaxMessageBytes)),
      line_(line),
      reason_(reason) {}

JsonLineReader::JsonLineReader(const std::string& path, bool drop_torn, std::size_t max_line_bytes)
    : path_(path), drop_torn_(drop_torn), max_line_bytes_(max_line_bytes) {
  const std::string reason = core::NotRegularFileReason(path);
  if (!reason.empty()) throw JsonLineError(path, 0, "cannot read the file: " + reason);
  // O_NONBLOCK: a FIFO put in the file's place after the check must not block the open
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  struct stat st;
  if (fd_ < 0 || ::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    const std::string why = fd_ < 0 ? std::strerror(errno) : "it is not a regular file";
    if (fd_ >= 0) ::close(fd_);
    throw JsonLineError(path, 0, "cannot read the file: " + why);
  }
  block_.resize(std::size_t{1} << 16);
}

JsonLineReader::~JsonLineReader() {
  if (fd_ >= 0) ::close(fd_);
}

bool JsonLineReader::Refill() {
  for (;;) {
    const ssize_t n = ::read(fd_, block_.data(), block_.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw JsonLineError(path_, 0, std::string("read failed: ") + std::strerror(errno));
    block_start_ = 0;
    block_end_ = static_cast<std::size_t>(n);
    return n > 0;
  }
}

bool JsonLineReader::NextLine(std::string_view* line, bool* complete) {
  text_.clear();
  *complete = false;
  // up to the newline, block by block; never more than max_line_bytes_ bytes in memory
  while (!*complete) {
    if (block_start_ == block_end_ && !Refill()) break;
    const char* start = block_.data() + block_start_;
    const std::size_t available = block_end_ - block_start_;
    const void* newline = std::memchr(start, '\n', available);
    const std::size_t take =
        newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - start) + 1
                : available;
    if (text_.size() + take > max_line_bytes_) {
      throw JsonLineError(path_, line_ + 1,
                          "the line is longer than " + std::to_string(max_line_bytes_) + " bytes");
    }
    text_.append(start, take);
    block_start_ += take;
    *complete = newline != nullptr;
  }
  if (text_.empty()) return false;
  ++line_;
  std::string_view text(text_);
  if (*complete) {
    complete_bytes_ += text.size();
    text.remove_suffix(1);
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  }
  if (line_ == 1 && text.substr(0, 3) == "\xef\xbb\xbf") text.remove_prefix(3);
  *line = text;
  return true;
}

bool JsonLineReader::Next(nlohmann::json* record) {
  std::string_view line;
  bool complete = false;
  if (!NextLine(&line, &complete)) return false;
  if (!complete) {
    // a file of a byte-order mark alone holds no line, as for ParseJsonLines
    if (drop_torn_ || line.empty()) return false;
    throw JsonLineError(path_, line_, "the last line is incomplete");
  }
  *record = ParseLine(line, path_, line_);
  return true;
}

}  // namespace mend::campaign
