// Progress of a long campaign on stderr: done/total, trials per second, ETA and the running
// success rate per policy; one redrawn line on a terminal, a plain line every few seconds
// otherwise (CI logs).
#ifndef MEND_TOOLS_CLI_CAMPAIGN_PROGRESS_H_
#define MEND_TOOLS_CLI_CAMPAIGN_PROGRESS_H_

#include <string>

#include "tools/campaign/runner/campaign_runner.h"

namespace mend::tools {

class ProgressPrinter {
 public:
  ProgressPrinter();
  void Update(const campaign::CampaignProgress& progress);
  // Ends the redrawn line (a newline on a terminal).
  void Finish();

  // The line for `progress` (without a newline).
  static std::string Line(const campaign::CampaignProgress& progress);

 private:
  bool terminal_;
  double last_s_ = -1;
  bool drawn_ = false;
};

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_CAMPAIGN_PROGRESS_H_
