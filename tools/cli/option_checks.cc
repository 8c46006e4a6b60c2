#include "tools/cli/option_checks.h"

#include <cstdio>
#include <string>

#include "core/number_text.h"
#include "tools/campaign/io/usage_error.h"
#include "tools/campaign/runner/indexed_runner.h"

namespace mend::tools {
namespace {

// "'TEXT' PROBLEM", with `expected` when the problem does not give the range ("is not a
// finite number"); "" when `converted` holds a value (CLI11's "no error").
template <typename T>
std::string Refusal(const std::string& text, const core::Converted<T>& converted,
                    const std::string& expected) {
  if (converted.ok()) return "";
  const std::string& problem = converted.problem;
  const bool ranged = problem.find("range") != std::string::npos || problem.rfind("must", 0) == 0;
  return "'" + text + "' " + problem + (ranged ? "" : "; expected " + expected);
}

std::string Shortest(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

}  // namespace

CLI::Validator IntegerIn(std::int64_t lo, std::int64_t hi) {
  const std::string expected = "an integer in " + std::to_string(lo) + ".." + std::to_string(hi);
  return CLI::Validator(
      [=](std::string& text) {
        const core::Converted<std::int64_t> value = core::ToInteger(text, lo, hi);
        const std::string refusal = Refusal(text, value, expected);
        // decimal for CLI11 too, which would read "010" as octal 8 and refuse "09"
        if (refusal.empty()) text = std::to_string(*value.value);
        return refusal;
      },
      "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]");
}

CLI::Validator NotEmpty() {
  return CLI::Validator(
      [](std::string& text) {
        return text.empty() ? std::string("an empty value; give one, or leave the option out")
                            : std::string();
      },
      "");
}

void RefuseEmptyValues(CLI::App* app) {
  for (CLI::Option* option : app->get_options()) {
    if (option->get_type_size_min() > 0) option->check(NotEmpty());
  }
  for (CLI::App* command : app->get_subcommands([](const CLI::App*) { return true; })) {
    RefuseEmptyValues(command);
  }
}

CLI::Validator NumberIn(double lo, double hi) {
  const std::string expected = "a number in [" + Shortest(lo) + ", " + Shortest(hi) + "]";
  return CLI::Validator(
      [=](std::string& text) { return Refusal(text, core::ToNumber(text, lo, hi), expected); },
      "FLOAT in [" + Shortest(lo) + " - " + Shortest(hi) + "]");
}

CLI::Option* AddSeedOption(CLI::App* command, std::uint64_t* seed, const std::string& help) {
  return command->add_option("--seed", *seed, help + " (0..2^63-1)")
      ->transform(IntegerIn(0, kMaxSeed))
      ->capture_default_str();
}

CLI::Option* AddJobsOption(CLI::App* command, int* jobs, const std::string& what,
                           const std::string& default_is) {
  const int hardware = campaign::HardwareThreads();
  return command
      ->add_option("--jobs", *jobs,
                   "Worker threads, " + what + " (default: " + default_is + "; " +
                       std::to_string(hardware) + " hardware threads here). Capped at twice the " +
                       "hardware threads (" + std::to_string(campaign::MaxJobs()) +
                       ") and at one per item; the start-up line prints the count used")
      ->transform(IntegerIn(1, std::numeric_limits<int>::max()));
}

std::pair<int, int> ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  if (slash != std::string::npos) {
    constexpr std::int64_t kMaxShards = 1 << 20;
    const auto i = core::ToInteger(std::string_view(text).substr(0, slash), 0, kMaxShards);
    const auto n = core::ToInteger(std::string_view(text).substr(slash + 1), 1, kMaxShards);
    if (i.ok() && n.ok() && *i.value < *n.value) {
      return {static_cast<int>(*i.value), static_cast<int>(*n.value)};
    }
  }
  throw campaign::UsageError("--shard " + text + ": expected I/N with 0 <= I < N, e.g. 0/4");
}

}  // namespace mend::tools
