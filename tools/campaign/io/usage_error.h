// The two kinds of bad input the mend command line reports with exit code 2.
#ifndef MEND_TOOLS_CAMPAIGN_IO_USAGE_ERROR_H_
#define MEND_TOOLS_CAMPAIGN_IO_USAGE_ERROR_H_

#include <stdexcept>

namespace mend::campaign {

// Bad input the CLI reports with exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input already said as diagnostics (`file:line: error: ...` lines, core/diagnostic.h):
// the CLI prints what() as it is, without its "mend: error: " prefix, and exits 2.
class DiagnosticsError : public UsageError {
 public:
  using UsageError::UsageError;
};

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_IO_USAGE_ERROR_H_
