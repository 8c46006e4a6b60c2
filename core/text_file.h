// The one way MEND reads an input text file (knowledge, plans, outcome models, test matrices,
// campaign configs, result records): only a regular file, at most a given size, read once and
// without blocking, with a UTF-8 byte-order mark removed and CR and CRLF line ends made LF.
#ifndef MEND_CORE_TEXT_FILE_H_
#define MEND_CORE_TEXT_FILE_H_

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostic.h"

namespace mend::core {

//---------------------------------------------------------------------------------------------
// Limits, each far above the largest file MEND ships

inline constexpr std::size_t kMaxKnowledgeFileBytes = std::size_t{4} << 20;  // .kb, .plan
inline constexpr std::size_t kMaxTableFileBytes = std::size_t{4} << 20;      // test-matrix CSV
inline constexpr std::size_t kMaxConfigFileBytes = std::size_t{1} << 20;     // campaign TOML
inline constexpr std::size_t kMaxRecordFileBytes = std::size_t{1} << 30;     // results.jsonl
// How deep lists may nest in a knowledge or outcome-model file (the shipped files use 3).
inline constexpr int kMaxNestingDepth = 64;

//---------------------------------------------------------------------------------------------
// Reading

// A file's path and its text as ReadTextFile returns it.
struct SourceText {
  std::string path;
  std::string text;
};

// kNormalise: the text as parsers want it (NormaliseText); kBytes: byte for byte (for files
// MEND wrote itself and compares or truncates, such as a campaign's config.toml).
enum class TextMode { kNormalise, kBytes };

// Reads the file at `path`. Anything but a regular file (a directory, a FIFO, a device) is
// refused before it is opened; a FIFO swapped in between is opened without blocking and refused
// too. A file of more than `max_bytes` bytes is refused. Every refusal is one diagnostic naming
// `path`, e.g. "x.kb: error: cannot read the file: it is a directory".
Parsed<std::string> ReadTextFile(const std::string& path, std::size_t max_bytes,
                                 TextMode mode = TextMode::kNormalise);

// Why the file at `path` cannot be read as a regular file ("No such file or directory", "it is
// a directory", "it is a FIFO (named pipe), not a regular file"), or "" when it can; opens
// nothing, so a FIFO cannot block. For readers of files other than text (MJCF scenes).
std::string NotRegularFileReason(const std::string& path);

// ReadTextFile for each of `paths`, in order; the files that could not be read are left out
// and their diagnostics added to `diagnostics`.
std::vector<SourceText> ReadTextFiles(const std::vector<std::string>& paths, std::size_t max_bytes,
                                      std::vector<Diagnostic>* diagnostics);

//---------------------------------------------------------------------------------------------
// Text from memory

// `text` without a leading UTF-8 byte-order mark, with each CRLF and each lone CR made LF.
std::string NormaliseText(std::string_view text);

// The text a parser reads: `text` itself when it is already normal, else NormaliseText(text)
// kept in `storage`. Parsers call this first, so text from memory reads as text from a file.
std::string_view PrepareText(std::string_view text, std::string* storage);

// An error at `file` when `text` has more than `max_bytes` bytes (for text from memory).
bool CheckTextSize(std::string_view text, std::size_t max_bytes, const std::string& file,
                   DiagnosticSink* sink);

// "4194304 bytes (4 MiB)" for messages.
std::string ByteCount(std::size_t bytes);

}  // namespace mend::core

#endif  // MEND_CORE_TEXT_FILE_H_
