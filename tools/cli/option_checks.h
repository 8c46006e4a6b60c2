// Checks of command-line values, run on the text before CLI11 converts it: integers and numbers
// go through core/number_text.h, so "-1" never wraps into an unsigned seed and NaN or infinity
// never passes a range. A refusal reads "--FLAG: 'TEXT' is out of range LO..HI".
#ifndef MEND_TOOLS_CLI_OPTION_CHECKS_H_
#define MEND_TOOLS_CLI_OPTION_CHECKS_H_

#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

namespace mend::tools {

// The seeds every subcommand accepts: those a campaign config accepts (0..2^63-1).
inline constexpr std::int64_t kMaxSeed = std::numeric_limits<std::int64_t>::max();

// Integers in [lo, hi], written in decimal ("010" is ten, never octal eight). Rewrites the text
// to its plain decimal form, so add it with ->transform(), not ->check().
CLI::Validator IntegerIn(std::int64_t lo, std::int64_t hi);

// A value that is not empty (`--config ''` is refused, not read as "the default").
CLI::Validator NotEmpty();

// Adds NotEmpty to every option of `app` and its subcommands that takes a value.
void RefuseEmptyValues(CLI::App* app);

// Finite numbers in [lo, hi].
CLI::Validator NumberIn(double lo, double hi);

// Adds --seed to `command`, checked against 0..kMaxSeed.
CLI::Option* AddSeedOption(CLI::App* command, std::uint64_t* seed, const std::string& help);

// Adds --jobs to `command`: 1 or more; left out, `default_is` ("the hardware threads"). The
// subcommand caps it with campaign::ClampJobs and prints the count it starts.
CLI::Option* AddJobsOption(CLI::App* command, int* jobs, const std::string& what,
                           const std::string& default_is = "the hardware threads");

// "I/N" -> (I, N) with 0 <= I < N, else throws campaign::UsageError "--shard TEXT: expected
// I/N with 0 <= I < N, e.g. 0/4".
std::pair<int, int> ParseShard(const std::string& text);

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_OPTION_CHECKS_H_
