// Tests for tools/campaign/config/external_policies.cc: [policies.NAME] read, checked and
// written back canonically.
#include "tools/campaign/config/external_policies.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/campaign/config/canonical_toml.h"

namespace mend::campaign {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::optional<CampaignConfig> Parse(const std::string& text, std::vector<std::string>* errors) {
  std::vector<ConfigError> found;
  std::optional<CampaignConfig> config = ParseCampaignConfig(text, "/cfg/t.toml", &found);
  for (const ConfigError& e : found) errors->push_back(e.ToString());
  return config;
}

TEST(ExternalPoliciesTest, ReadWithDefaultsAndTheFolderAbsolute) {
  std::vector<std::string> errors;
  const std::optional<CampaignConfig> config = Parse(
      "[campaign]\npolicies = [\"mend\", \"my-llm\"]\n\n[policies.my-llm]\n"
      "command = [\"python3\", \"p.py\", \"--fast\"]\ndecision_timeout_s = 2.5\n"
      "\n[policies.bt]\ncommand = [\"bt\"]\ndir = \"policies/bt\"\nimages = false\n",
      &errors);
  ASSERT_TRUE(config.has_value()) << errors.front();
  ASSERT_EQ(config->external_policies.size(), 2u);
  const ExternalPolicySpec& llm = config->external_policies[0];
  EXPECT_EQ(llm.name, "my-llm");
  EXPECT_THAT(llm.command, ElementsAre("python3", "p.py", "--fast"));
  EXPECT_EQ(llm.dir, "/cfg");
  EXPECT_EQ(llm.decision_timeout_s, 2.5);
  EXPECT_EQ(llm.line, 4);
  EXPECT_EQ(config->external_policies[1].dir, "/cfg/policies/bt");
  EXPECT_EQ(config->external_policies[1].decision_timeout_s, 10);
  EXPECT_EQ(FindExternalPolicy(*config, "bt"), &config->external_policies[1]);
  EXPECT_EQ(FindExternalPolicy(*config, "mend"), nullptr);
}

TEST(ExternalPoliciesTest, TheCanonicalFormReadsBackTheSame) {
  std::vector<std::string> errors;
  const std::optional<CampaignConfig> config =
      Parse("[policies.q]\ncommand = [\"python3\", \"a \\\"b\\\".py\"]\ndir = \"sub\"\n", &errors);
  ASSERT_TRUE(config.has_value()) << errors.front();
  const std::string canonical = CanonicalToml(*config);
  EXPECT_THAT(canonical, HasSubstr("[policies.q]\ncommand = [\"python3\", \"a \\\"b\\\".py\"]\n"
                                   "dir = \"/cfg/sub\"\ndecision_timeout_s = 10.0\n"));
  const std::optional<CampaignConfig> again = Parse(canonical, &errors);
  ASSERT_TRUE(again.has_value()) << errors.front();
  EXPECT_EQ(CanonicalToml(*again), canonical);
}

TEST(ExternalPoliciesTest, BadDeclarationsNameTheLineAndKey) {
  std::vector<std::string> errors;
  EXPECT_FALSE(Parse("[policies.Bad_Name]\ncommand = [\"x\"]\n\n[policies.a]\ncommand = \"x\"\n"
                     "\n[policies.b]\ncommand = []\ndecision_timeout_s = 0\n\n[policies.c]\n"
                     "command = [\"x\", 3]\nimages = \"yes\"\n\n[policies]\nd = 4\n",
                     &errors)
                   .has_value());
  EXPECT_THAT(
      errors,
      ElementsAre(
          "/cfg/t.toml:1: error: policies.Bad_Name: a policy name is lower-case letters, digits "
          "and '-' (e.g. my-policy)",
          "/cfg/t.toml:5: error: policies.a.command: expected an array of strings (the program "
          "and its arguments), got a string",
          "/cfg/t.toml:8: error: policies.b.command: needs at least the program",
          "/cfg/t.toml:9: error: policies.b.decision_timeout_s: got 0; a decision timeout must "
          "be in (0, 3600] s",
          "/cfg/t.toml:12: error: policies.c.command[1]: expected a string, got an integer",
          "/cfg/t.toml:13: error: policies.c.images: expected true or false, got a string",
          "/cfg/t.toml:16: error: policies.d: expected a table ([policies.d]), got an integer"));
}

}  // namespace
}  // namespace mend::campaign
