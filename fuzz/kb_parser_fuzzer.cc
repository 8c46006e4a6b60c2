// libFuzzer target for core/kb/kb_parser.cc (and core/kb/sexpr.cc, core/kb/statement.cc).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/kb/kb_parser.h"
#include "fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const mend::core::Parsed<mend::core::KnowledgeBase> parsed =
      mend::core::ParseKnowledgeBase(text, "fuzz.kb");
  mend::fuzz::CheckDiagnostics(parsed.ok(), parsed.diagnostics);
  return 0;
}
