// Checks of command-line values, run on the text before CLI11 converts it: integers and numbers
// go through core/number_text.h, so "-1" never wraps into an unsigned seed and NaN or infinity
// never passes a range. A refusal reads "--FLAG: 'TEXT' is out of range LO..HI".
#ifndef MEND_TOOLS_CLI_OPTION_CHECKS_H_
#define MEND_TOOLS_CLI_OPTION_CHECKS_H_

#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>

namespace mend::tools {

// The seeds every subcommand accepts: those a campaign config accepts (0..2^63-1).
inline constexpr std::int64_t kMaxSeed = std::numeric_limits<std::int64_t>::max();

// Integers in [lo, hi].
CLI::Validator IntegerIn(std::int64_t lo, std::int64_t hi);

// Finite numbers in [lo, hi].
CLI::Validator NumberIn(double lo, double hi);

// Adds --seed to `command`, checked against 0..kMaxSeed.
CLI::Option* AddSeedOption(CLI::App* command, std::uint64_t* seed, const std::string& help);

// Adds --jobs to `command`: 1 or more; left out, `default_is` ("the hardware threads"). The
// subcommand caps it with campaign::ClampJobs and prints the count it starts.
CLI::Option* AddJobsOption(CLI::App* command, int* jobs, const std::string& what,
                           const std::string& default_is = "the hardware threads");

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_OPTION_CHECKS_H_
