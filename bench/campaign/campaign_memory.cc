// Peak memory of a long campaign: runs N trials of smoke.toml under one policy and prints the
// peak RSS (VmHWM) after record 1,000 and after the last one.
//   build/bench/campaign/bench_campaign_memory [TRIALS] [POLICY]
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/knowledge_loader.h"
#include "recovery/outcome_model_parser.h"
#include "tools/campaign/runner/campaign_dir.h"
#include "tools/campaign/runner/campaign_runner.h"

namespace {

long PeakRssKb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mend;
  const std::string data = MEND_BENCH_DATA_DIR;
  const int trials = argc > 1 ? std::atoi(argv[1]) : 10000;
  const std::string policy = argc > 2 ? argv[2] : "none";
  auto knowledge = core::LoadDefaultKnowledge(data);
  auto models =
      recovery::LoadOutcomeModelFiles(recovery::DefaultOutcomeModelFiles(data), *knowledge.value);
  std::vector<campaign::ConfigError> errors;
  auto config = campaign::LoadCampaignConfig(data + "/bench/campaigns/smoke.toml", &errors);
  config->trials = trials;
  config->policies = {policy};
  const std::string dir = std::filesystem::temp_directory_path() / "mend_bench_memory";
  std::filesystem::remove_all(dir);
  auto claim = campaign::ClaimCampaignDir("--out", dir, campaign::Claim::kCreate);
  claim->Keep();
  campaign::CampaignRunOptions options;
  options.out_dir = dir;
  options.data_dir = data;
  options.jobs = 2;
  int next_mark = 1000;  // then every 2,000 records, and the last
  options.progress = [&](const campaign::CampaignProgress& p) {
    if (p.done < next_mark && p.done != p.total) return;
    std::printf("record %d: peak RSS %ld kB (%.0f s)\n", p.done, PeakRssKb(), p.elapsed_s);
    std::fflush(stdout);
    while (next_mark <= p.done) next_mark = next_mark == 1000 ? 2000 : next_mark + 2000;
  };
  campaign::RunCampaign(*config, options, *knowledge.value, &*models.value);
  claim.reset();
  std::filesystem::remove_all(dir);
  return 0;
}
