// libFuzzer target for tools/campaign/external/policy_message.cc (what an external policy
// writes, the least trusted input mend reads).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "tools/campaign/external/policy_message.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string line(reinterpret_cast<const char*>(data), size);
  std::string error;
  const std::optional<mend::campaign::PolicyMessage> message =
      mend::campaign::ParsePolicyMessage(line, &error);
  // a message exactly when there is no error, and the error can go into a record
  if (message.has_value() == !error.empty()) std::abort();
  try {
    (void)nlohmann::json(error).dump();
  } catch (const nlohmann::json::exception&) {
    std::abort();
  }
  if (message) {
    for (const std::string& step : message->steps) (void)mend::campaign::ParseStepText(step);
  }
  (void)mend::campaign::ParseStepText(line);
  return 0;
}
