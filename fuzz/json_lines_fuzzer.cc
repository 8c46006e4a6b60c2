// libFuzzer target for tools/campaign/io/json_lines.cc (the --resume and --merge record reader).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "tools/campaign/io/json_lines.h"
#include "tools/campaign/io/usage_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (bool drop_torn : {false, true}) {
    try {
      mend::campaign::ParseJsonLines(text, "fuzz.jsonl", drop_torn);
    } catch (const mend::campaign::UsageError& e) {
      // the message names the file and is printable
      const std::string_view message = e.what();
      if (message.substr(0, 11) != "fuzz.jsonl:") std::abort();
      for (char c : message) {
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) std::abort();
      }
    }
  }
  return 0;
}
