#include "core/operative/completion.h"

#include <array>
#include <utility>

namespace mend::core {
namespace {

constexpr std::array<std::pair<Completion, std::string_view>, 6> kNames{{
    {Completion::kCompleted, "COMPLETED"},
    {Completion::kToleranceExceeded, "TOLERANCE-EXCEEDED"},
    {Completion::kSaturation, "SATURATION"},
    {Completion::kNotReachable, "NOT-REACHABLE"},
    {Completion::kNotFound, "NOT-FOUND"},
    {Completion::kSimulationFault, "SIMULATION-FAULT"},
}};

}  // namespace

std::string_view CompletionName(Completion completion) {
  for (const auto& [value, name] : kNames) {
    if (value == completion) return name;
  }
  return "UNKNOWN";
}

std::optional<Completion> CompletionFromName(std::string_view name) {
  for (const auto& [value, text] : kNames) {
    if (text == name) return value;
  }
  return std::nullopt;
}

}  // namespace mend::core
