// libFuzzer target for tools/campaign/config/campaign_config.cc (TOML through toml++, then
// config_reader.cc, config_schema.cc, servo_reader.cc).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/diagnostic.h"
#include "tools/campaign/config/campaign_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<mend::campaign::ConfigError> errors;
  const std::optional<mend::campaign::CampaignConfig> config =
      mend::campaign::ParseCampaignConfig(text, "fuzz.toml", &errors);
  // a config comes back exactly when there is no error; every message is printable
  if (config.has_value() != errors.empty()) std::abort();
  for (const mend::campaign::ConfigError& error : errors) {
    const std::string line = error.ToString();
    for (char c : line) {
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) std::abort();
    }
  }
  return 0;
}
