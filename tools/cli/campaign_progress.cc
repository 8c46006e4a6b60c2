#include "tools/cli/campaign_progress.h"

#include <unistd.h>

#include <cstdio>

namespace mend::tools {

ProgressPrinter::ProgressPrinter() : terminal_(isatty(fileno(stderr)) != 0) {}

std::string ProgressPrinter::Line(const campaign::CampaignProgress& p) {
  char buffer[160];
  const int new_done = p.done - p.resumed;
  const double rate = p.elapsed_s > 0 ? new_done / p.elapsed_s : 0;
  const double eta = rate > 0 ? (p.total - p.done) / rate : 0;
  std::snprintf(buffer, sizeof buffer, "campaign: %d/%d records, %.2f/s, ETA %.0f s;", p.done,
                p.total, rate, eta);
  std::string line = buffer;
  for (const auto& [policy, counts] : p.successes) {
    std::snprintf(buffer, sizeof buffer, " %s %.0f%%", policy.c_str(),
                  counts.second ? 100.0 * counts.first / counts.second : 0.0);
    line += buffer;
  }
  return line;
}

void ProgressPrinter::Update(const campaign::CampaignProgress& progress) {
  const double every = terminal_ ? 0.2 : 5.0;
  const bool last = progress.done == progress.total;
  if (!last && last_s_ >= 0 && progress.elapsed_s - last_s_ < every) return;
  last_s_ = progress.elapsed_s;
  const std::string line = Line(progress);
  if (terminal_) {
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
    drawn_ = true;
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

void ProgressPrinter::Finish() {
  if (terminal_ && drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace mend::tools
