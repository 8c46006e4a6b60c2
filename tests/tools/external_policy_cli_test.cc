// Tests for external policies (tools/campaign/external/, protocol.md) through `mend campaign`
// and `mend run`: the Python retry gives the built-in retry's records on the smoke campaign,
// the same bytes for any --jobs; every fault of a policy ends its trial with its status and
// message while the campaign goes on (the process restarted); and a C++ policy added in one
// file (recovery/policies/retry_fra_policy.cc) is in --help and runs in a campaign.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/tools/cli_runner.h"

namespace mend::tools {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using testing::ReadFile;
using testing::RunMend;

const std::string kData = MEND_TEST_DATA_DIR;
const std::string kSmoke = kData + "/bench/campaigns/smoke.toml";
const std::string kFaultPolicy = kData + "/tests/tools/external/fault_policy.py";

std::vector<json> Records(const fs::path& dir) {
  std::vector<json> records;
  std::istringstream in(ReadFile((dir / "results.jsonl").string()));
  for (std::string line; std::getline(in, line);) records.push_back(json::parse(line));
  return records;
}

// The smoke config with [policies.fault-MODE] for each mode, run by fault_policy.py.
std::string FaultConfig(const fs::path& dir, const std::vector<std::string>& modes,
                        double timeout_s) {
  std::string text = ReadFile(kSmoke);
  text = text.substr(0, text.find("\n[policies."));  // its py-retry is relative to bench/
  for (const std::string& mode : modes) {
    text += "\n[policies.fault-" + mode + "]\ncommand = [\"python3\", \"" + kFaultPolicy +
            "\", \"" + mode + "\", \"" + (dir / (mode + ".starts")).string() +
            "\"]\ndecision_timeout_s = " + std::to_string(timeout_s) + "\n";
  }
  const fs::path path = dir / "faults.toml";
  std::ofstream(path) << text;
  return path.string();
}

int Lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(ExternalPolicyCampaign, PythonRetryEqualsTheBuiltInRetryForAnyJobs) {
  const fs::path dir = testing::FreshTempDir("py_retry");
  const testing::CliResult two =
      RunMend("campaign --config " + kSmoke +
              " --policy retry,py-retry --trials 30 --jobs 2 --out " + (dir / "two").string());
  ASSERT_EQ(two.exit_code, 0) << two.output;
  const std::vector<json> records = Records(dir / "two");
  ASSERT_EQ(records.size(), 60u);
  int failed = 0;
  for (std::size_t i = 0; i < records.size(); i += 2) {
    json retry = records[i], python = records[i + 1];
    ASSERT_EQ(retry["policy"], "retry");
    ASSERT_EQ(python["policy"], "py-retry");
    failed += !retry["failures"].empty();
    python["policy"] = "retry";
    EXPECT_EQ(python, retry) << "trial " << retry["trial"];
  }
  EXPECT_GE(failed, 10);  // the comparison covers many failures, not only clean trials
  const json summary = json::parse(ReadFile((dir / "two" / "summary.json").string()));
  const json& pair = summary["paired"]["py-retry_vs_retry"];
  EXPECT_EQ(pair["difference"].get<double>(), 0.0) << pair.dump();
  EXPECT_EQ(pair["a_only"].get<int>() + pair["b_only"].get<int>(), 0) << pair.dump();

  // the same bytes for one worker, two, and more workers than cores
  std::string first;
  for (const char* jobs : {"1", "2", "4"}) {
    const fs::path out = dir / (std::string("jobs") + jobs);
    const testing::CliResult run =
        RunMend("campaign --config " + kSmoke + " --policy py-retry --trials 30 --jobs " + jobs +
                " --no-pictures --out " + out.string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const std::string results = ReadFile((out / "results.jsonl").string());
    ASSERT_EQ(Lines(results), 30);
    if (first.empty()) first = results;
    EXPECT_EQ(results, first) << "--jobs " << jobs;
  }
  fs::remove_all(dir);
}

TEST(ExternalPolicyCampaign, ShardsMergedEqualTheWholeRun) {
  const fs::path dir = testing::FreshTempDir("py_shards");
  const std::string flags =
      "campaign --config " + kSmoke + " --policy retry,py-retry --trials 8 --jobs 2 --no-pictures";
  ASSERT_EQ(RunMend(flags + " --out " + (dir / "whole").string()).exit_code, 0);
  for (const char* shard : {"0", "1"}) {
    const testing::CliResult run = RunMend(flags + " --shard " + shard + "/2 --out " +
                                           (dir / (std::string("shard") + shard)).string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  const testing::CliResult merged =
      RunMend("campaign --merge " + (dir / "shard0").string() + " " + (dir / "shard1").string() +
              " --no-pictures --out " + (dir / "merged").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_EQ(ReadFile((dir / "merged" / "results.jsonl").string()),
            ReadFile((dir / "whole" / "results.jsonl").string()));
  fs::remove_all(dir);
}

struct Fault {
  std::string mode;
  std::string status;
  std::string message;  // in every faulted record's error
};

class ExternalPolicyFault : public ::testing::TestWithParam<Fault> {};

TEST_P(ExternalPolicyFault, EndsTheTrialWithItsStatusAndTheCampaignGoesOn) {
  const Fault& fault = GetParam();
  const fs::path dir = testing::FreshTempDir("fault_" + fault.mode);
  const std::string config = FaultConfig(dir, {fault.mode}, fault.mode == "slow" ? 1.0 : 20.0);
  const testing::CliResult result =
      RunMend("campaign --config " + config + " --policy fault-" + fault.mode +
              " --trials 6 --jobs 1 --no-pictures --out " + (dir / "out").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::vector<json> records = Records(dir / "out");
  ASSERT_EQ(records.size(), 6u);
  int faulted = 0;
  for (const json& record : records) {
    const bool asked = !record["failures"].empty() || fault.mode.ends_with("-hello");
    if (!asked) {
      EXPECT_EQ(record["status"], "success") << record.dump();
      continue;
    }
    ++faulted;
    EXPECT_EQ(record["status"], fault.status) << record.dump();
    EXPECT_THAT(record["error"].get<std::string>(), HasSubstr("policy fault-" + fault.mode + ": "));
    EXPECT_THAT(record["error"].get<std::string>(), HasSubstr(fault.message));
    EXPECT_FALSE(record["success"].get<bool>());
  }
  EXPECT_GE(faulted, 2) << "the smoke worlds should fail in a few of 6 trials";
  // a faulted process is never asked again: a new one for the next trial (one worker)
  const int starts = Lines(ReadFile((dir / (fault.mode + ".starts")).string()));
  EXPECT_GE(starts, faulted);
  EXPECT_LE(starts, faulted + 1);
  const std::string log =
      ReadFile((dir / "out" / "policies" / ("fault-" + fault.mode + ".stderr.log")).string());
  EXPECT_LE(log.size(), static_cast<std::size_t>(starts) * ((1u << 20) + 100));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    EveryFault, ExternalPolicyFault,
    ::testing::Values(
        Fault{"not-json", "policy_error", "'this is not json': not JSON"},
        Fault{"unknown-verb", "policy_error", "no verb"},
        Fault{"unknown-key", "policy_error", "unknown key 'expalnation'"},
        Fault{"unknown-action", "policy_error", "no action or plan FLY"},
        Fault{"wrong-arity", "policy_error", "GRASP takes 1 argument(s), not 0"},
        Fault{"unknown-test", "policy_error", "gather 'X-RAY-TEST'"},
        Fault{"bad-explanation", "policy_error", "not of the form REASON@ACTION"},
        Fault{"bad-outcome", "policy_error", "outcome 'ON-THE-MOON'"},
        Fault{"slow", "policy_timeout", "no reply to failure within 1 s (decision_timeout_s)"},
        Fault{"exit", "policy_error", "exited with status 3 before replying to failure"},
        Fault{"crash", "policy_error", "killed by signal 11"},
        Fault{"huge-line", "policy_error", "longer than 1048576 bytes"},
        Fault{"wrong-protocol-hello", "policy_error", "speaks protocol 2; mend speaks 1"},
        Fault{"exit-hello", "policy_error", "exited with status 4 before replying to hello"}),
    [](const ::testing::TestParamInfo<Fault>& info) {
      std::string name = info.param.mode;
      for (char& c : name) c = c == '-' ? '_' : c;
      return name;
    });

TEST(ExternalPolicyCampaign, AStderrFloodIsCappedInItsLogAndTheAnswerStands) {
  const fs::path dir = testing::FreshTempDir("fault_flood");
  const std::string config = FaultConfig(dir, {"stderr-flood"}, 20.0);
  const testing::CliResult result = RunMend("campaign --config " + config +
                                            " --policy fault-stderr-flood --trials 6 --jobs 2 "
                                            "--out " +
                                            (dir / "out").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  int aborted = 0;
  for (const json& record : Records(dir / "out")) {
    if (record["failures"].empty()) continue;
    EXPECT_EQ(record["status"], "human_aid") << record.dump();  // its abort, not a fault
    ++aborted;
  }
  EXPECT_GE(aborted, 2);
  const int starts = Lines(ReadFile((dir / "stderr-flood.starts").string()));
  const std::string log =
      ReadFile((dir / "out" / "policies" / "fault-stderr-flood.stderr.log").string());
  EXPECT_THAT(log, HasSubstr("[mend: stderr truncated after 1048576 bytes]"));
  EXPECT_LE(log.size(), static_cast<std::size_t>(starts) * ((1u << 20) + 100));
  fs::remove_all(dir);
}

TEST(ExternalPolicyCampaign, ItsExplanationAndOutcomeAreScoredAsMendsAre) {
  const fs::path dir = testing::FreshTempDir("scored");
  const std::string config = FaultConfig(dir, {"scored"}, 20.0);
  const testing::CliResult result = RunMend("campaign --config " + config +
                                            " --policy fault-scored --trials 12 --jobs 2 "
                                            "--no-pictures --out " +
                                            (dir / "out").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  int explained = 0, identified = 0;
  for (const json& record : Records(dir / "out")) {
    if (record["failures"].empty()) continue;
    const json& failure = record["failures"][0];
    EXPECT_EQ(record["status"], "human_aid") << record.dump();
    ASSERT_TRUE(failure["explanation"].is_object()) << failure.dump();
    const std::string kind = failure["explanation"]["kind"];
    EXPECT_EQ(kind.substr(kind.find('@') + 1),
              failure["action"].get<std::string>().substr(
                  0, failure["action"].get<std::string>().find('(')));
    // scored against the true causes, as FRA's diagnosis is
    const json& causes = failure["true_causes"];
    EXPECT_EQ(failure["diagnosis_correct"].get<bool>(),
              std::find(causes.begin(), causes.end(), kind) != causes.end());
    ++explained;
    if (failure["identified_outcome"].is_string()) ++identified;
  }
  EXPECT_GE(explained, 3);
  EXPECT_GE(identified, 1);  // a MOVE-HAND-TO-GRASP failure: its model's first outcome
  const json summary = json::parse(ReadFile((dir / "out" / "summary.json").string()));
  EXPECT_TRUE(summary["per_policy"]["fault-scored"]["diagnosis_accuracy"].is_number());
  fs::remove_all(dir);
}

TEST(ExternalPolicyConfig, BadDeclarationsNameTheFileLineAndKey) {
  const fs::path dir = testing::FreshTempDir("bad_policies");
  std::string text = ReadFile(kSmoke);
  text = text.substr(0, text.find("\n[policies."));
  const int first = Lines(text) + 2;
  std::ofstream(dir / "bad.toml") << text + "\n[policies.mine]\ncomand = [\"python3\"]\n"  // typo
                                         + "\n[policies.pics]\ncommand = [\"x\"]\nimages = true\n";
  const testing::CliResult bad = RunMend("campaign --config " + (dir / "bad.toml").string() +
                                         " --out " + (dir / "out").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("bad.toml:" + std::to_string(first) +
                                    ": error: policies.mine: needs a command"));
  EXPECT_THAT(bad.output, HasSubstr("policies.mine.comand: unknown key; did you mean 'command'?"));
  EXPECT_THAT(bad.output, HasSubstr("policies.pics.images: images = true is not implemented"));
  // a built-in's name, and a policy of the list that is none of the config's
  std::ofstream(dir / "clash.toml") << text + "\n[policies.retry]\ncommand = [\"python3\"]\n";
  const testing::CliResult clash = RunMend("campaign --config " + (dir / "clash.toml").string() +
                                           " --out " + (dir / "out").string());
  EXPECT_EQ(clash.exit_code, 2) << clash.output;
  EXPECT_THAT(clash.output, HasSubstr("clash.toml:" + std::to_string(first) +
                                      ": error: policies.retry: 'retry' is a built-in"));
  std::string listed = text;
  const std::string none = "policies = [\"none\"";
  listed.replace(listed.find(none), none.size(), "policies = [\"mned\"");
  std::ofstream(dir / "listed.toml") << listed;
  const testing::CliResult unlisted = RunMend(
      "campaign --config " + (dir / "listed.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(unlisted.exit_code, 2) << unlisted.output;
  EXPECT_THAT(unlisted.output, HasSubstr("listed.toml:9: error: campaign.policies[0]: unknown "
                                         "policy 'mned'; did you mean 'mend'?"));
  EXPECT_FALSE(fs::exists(dir / "out" / "results.jsonl"));
  const testing::CliResult unknown = RunMend(
      "campaign --config " + kSmoke + " --policy retry,py-retyr --out " + (dir / "out2").string());
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.output, HasSubstr("unknown policy 'py-retyr'; did you mean 'py-retry'?"));
  fs::remove_all(dir);
}

TEST(ExternalPolicyRun, PolicyCommandRunsOnePlan) {
  const testing::CliResult result =
      RunMend("run --plan PICKUP --args ROCK1 --seed 3 --policy-command \"python3 " + kData +
              "/python/examples/retry.py\"");
  EXPECT_THAT(result.output, HasSubstr("(policy external;"));
  EXPECT_TRUE(result.exit_code == 0 || result.exit_code == 3) << result.output;
  const testing::CliResult missing =
      RunMend("run --plan PICKUP --args ROCK1 --policy-command \"no-such-program-xyz\"");
  EXPECT_EQ(missing.exit_code, 3) << missing.output;
  EXPECT_THAT(missing.output, HasSubstr("policy external: cannot start policy command "
                                        "'no-such-program-xyz'"));
}

TEST(RegisteredPolicy, OneNewFileIsInHelpAndInACampaign) {
  const testing::CliResult help = RunMend("campaign --help");
  EXPECT_THAT(help.output, HasSubstr("retry-fra (repeat the failed action once, then failure"));
  const fs::path dir = testing::FreshTempDir("retry_fra");
  const testing::CliResult result =
      RunMend("campaign --config " + kSmoke + " --policy retry-fra,fra --trials 6 --jobs 2 --out " +
              (dir / "out").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("retry-fra"));
  int retried_first = 0;
  for (const json& record : Records(dir / "out")) {
    if (record["policy"] != "retry-fra" || record["failures"].empty()) continue;
    // its first recovery repeats the failed action: no explanation, a patch
    EXPECT_TRUE(record["failures"][0]["explanation"].is_null()) << record.dump();
    retried_first += record["failures"][0]["decision"] == "patched";
  }
  EXPECT_GE(retried_first, 1);
  const json summary = json::parse(ReadFile((dir / "out" / "summary.json").string()));
  EXPECT_TRUE(summary["paired"].contains("retry-fra_vs_fra") ||
              summary["paired"].contains("fra_vs_retry-fra"))
      << summary["paired"].dump();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mend::tools
