#include "core/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace mend::core {
namespace {

constexpr std::string_view kByteOrderMark = "\xef\xbb\xbf";

// What a file that is not regular is, for messages.
std::string KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "it is a directory";
  if (S_ISFIFO(mode)) return "it is a FIFO (named pipe), not a regular file";
  if (S_ISSOCK(mode)) return "it is a socket, not a regular file";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "it is a device, not a regular file";
  return "it is not a regular file";
}

Parsed<std::string> Refuse(const std::string& path, const std::string& why) {
  Parsed<std::string> refused;
  refused.diagnostics.push_back(MakeError(SourceLocation{path, 0, 0}, why));
  return refused;
}

std::string TooBig(std::size_t max_bytes) {
  return "the file is larger than the limit of " + ByteCount(max_bytes);
}

// Reads all of `fd`, at most `max_bytes` + 1 bytes (one more tells that it is too big).
bool ReadAll(int fd, std::size_t max_bytes, std::string* text) {
  char buffer[1 << 16];
  while (text->size() <= max_bytes) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    if (n == 0) break;
    text->append(buffer, static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace

std::string ByteCount(std::size_t bytes) {
  std::string text = std::to_string(bytes) + " bytes";
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0) {
    text += " (" + std::to_string(bytes >> 20) + " MiB)";
  }
  return text;
}

std::string NotRegularFileReason(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return std::strerror(errno);
  return S_ISREG(info.st_mode) ? "" : KindOf(info.st_mode);
}

Parsed<std::string> ReadTextFile(const std::string& path, std::size_t max_bytes, TextMode mode) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    return Refuse(path, std::string("cannot read the file: ") + std::strerror(errno));
  }
  if (!S_ISREG(info.st_mode)) return Refuse(path, "cannot read the file: " + KindOf(info.st_mode));
  if (static_cast<std::size_t>(info.st_size) > max_bytes) return Refuse(path, TooBig(max_bytes));
  // O_NONBLOCK: a FIFO put in the file's place after stat() must not block the open
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return Refuse(path, std::string("cannot read the file: ") + std::strerror(errno));
  std::string text;
  const bool regular = ::fstat(fd, &info) == 0 && S_ISREG(info.st_mode);
  const bool read = regular && ReadAll(fd, max_bytes, &text);
  const int read_errno = errno;
  ::close(fd);
  if (!regular) return Refuse(path, "cannot read the file: " + KindOf(info.st_mode));
  if (!read) return Refuse(path, std::string("cannot read the file: ") + std::strerror(read_errno));
  if (text.size() > max_bytes) return Refuse(path, TooBig(max_bytes));
  Parsed<std::string> done;
  done.value = mode == TextMode::kNormalise ? NormaliseText(text) : std::move(text);
  return done;
}

std::vector<SourceText> ReadTextFiles(const std::vector<std::string>& paths, std::size_t max_bytes,
                                      std::vector<Diagnostic>* diagnostics) {
  std::vector<SourceText> files;
  for (const std::string& path : paths) {
    Parsed<std::string> read = ReadTextFile(path, max_bytes);
    for (Diagnostic& d : read.diagnostics) diagnostics->push_back(std::move(d));
    if (read.ok()) files.push_back(SourceText{path, std::move(*read.value)});
  }
  return files;
}

std::string NormaliseText(std::string_view text) {
  if (text.substr(0, kByteOrderMark.size()) == kByteOrderMark) {
    text.remove_prefix(kByteOrderMark.size());
  }
  std::string normal;
  normal.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r') {
      normal += text[i];
    } else if (i + 1 >= text.size() || text[i + 1] != '\n') {
      normal += '\n';  // a lone CR; a CR before LF is dropped
    }
  }
  return normal;
}

std::string_view PrepareText(std::string_view text, std::string* storage) {
  const bool normal = text.substr(0, kByteOrderMark.size()) != kByteOrderMark &&
                      text.find('\r') == std::string_view::npos;
  if (normal) return text;
  *storage = NormaliseText(text);
  return *storage;
}

bool CheckTextSize(std::string_view text, std::size_t max_bytes, const std::string& file,
                   DiagnosticSink* sink) {
  if (text.size() <= max_bytes) return true;
  sink->Error(SourceLocation{file, 0, 0}, TooBig(max_bytes));
  return false;
}

}  // namespace mend::core
