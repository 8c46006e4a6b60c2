// Tests for tools/campaign/report/falsify_report.h: the falsifier's page from modes.json and
// iterations.jsonl alone.
#include "tools/campaign/report/falsify_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace mend::campaign {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

nlohmann::json Modes() {
  const nlohmann::json estimate = {{"p", 0.0025},
                                   {"lo", 0.0022},
                                   {"hi", 0.0028},
                                   {"ess", 40.5},
                                   {"trusted", true},
                                   {"warning", ""},
                                   {"how", "the search's weights"}};
  nlohmann::json mode = {{"id", "mode-1"},
                         {"signature",
                          {{"action", "LIFT(ROCK1)"},
                           {"trigger", "POSTCONDITION IN-HAND(ROCK1)"},
                           {"true_causes", {"SLIDE-OUT@LIFT"}},
                           {"true_outcome", "-"}}},
                         {"size", 226},
                         {"region", {{{"key", "rock.friction"}, {"lo", 0.24}, {"hi", 0.33}}}},
                         {"branches", {{"servo.group.rock", "slippery-rock"}}},
                         {"probability", estimate},
                         {"representative",
                          {{"trial", 302},
                           {"status", "budget_exhausted"},
                           {"replay", "mend falsify --out f --replay 302"},
                           {"pictures", {"modes/mode-1-overview.png", "modes/mode-1-tree.dot"}}}}};
  return {{"config", "falsify-planted"},
          {"policy", "mend"},
          {"method", "ce"},
          {"budget", 600},
          {"seed", 1},
          {"trials", 600},
          {"failures", 230},
          {"constraint_failures_excluded", 4},
          {"counterexamples", 226},
          {"searched_keys", 12},
          {"estimate", estimate},
          {"nominal_iteration_estimate", estimate},
          {"modes", {mode}}};
}

TEST(FalsifyReportTest, ShowsTheEstimateProgressAndModesWithTheirReplays) {
  const std::vector<nlohmann::json> iterations = {
      {{"iteration", 0}, {"trials", 100}, {"level", 0.9}, {"lowest", 0.8}, {"counterexamples", 0}},
      {{"iteration", 1},
       {"trials", 100},
       {"level", 0.0},
       {"lowest", -0.5},
       {"counterexamples", 40}}};
  const std::string html =
      BuildFalsifyReportHtml(Modes(), iterations, {"modes/mode-1-overview.png"});
  EXPECT_THAT(html, HasSubstr("<section id=\"estimate\">"));
  EXPECT_THAT(html, HasSubstr("0.0025 [0.0022, 0.0028], ESS 40.5"));
  EXPECT_THAT(html, HasSubstr("data-chart=\"falsify_progress\""));
  EXPECT_THAT(html, HasSubstr("rock.friction in [0.24, 0.33]; servo.group.rock: slippery-rock"));
  EXPECT_THAT(html, HasSubstr("<code>mend falsify --out f --replay 302</code>"));
  EXPECT_THAT(html, HasSubstr("src=\"modes/mode-1-overview.png\""));
  EXPECT_THAT(html, Not(HasSubstr("mode-1-tree.dot\"")));    // DOT is not a picture
  EXPECT_THAT(html, HasSubstr("the search&#39;s weights"));  // escaped once
  EXPECT_THAT(html, Not(HasSubstr("&amp;#39;")));
  EXPECT_THAT(html, Not(HasSubstr("<section id=\"compare\">")));
}

TEST(FalsifyReportTest, APictureThatIsNotThereIsNotLinked) {
  const std::string html = BuildFalsifyReportHtml(Modes(), {}, {});
  EXPECT_THAT(html, Not(HasSubstr("<img")));
  EXPECT_THAT(html, HasSubstr("no iterations"));
}

}  // namespace
}  // namespace mend::campaign
