// Tests for recovery/outcome_model_loader.cc: the cross-checks against the knowledge base and
// plans, and loading files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/kb/kb_parser.h"
#include "core/plan/plan_parser.h"
#include "recovery/outcome_model_parser.h"
#include "tests/recovery/outcome_model_test_support.h"

namespace mend::recovery {
namespace {

using test::DataPath;
using test::Edited;
using test::Messages;
using ::testing::ElementsAre;
using ::testing::IsEmpty;

// A knowledge base and plan library for the cross-checks: MOVE (rock), STEP (frame), OPEN,
// and the plan SEARCH (rock frame).
core::Knowledge SmallKnowledge() {
  core::Parsed<core::KnowledgeBase> kb = core::ParseKnowledgeBase(
      "(ACTION-TYPE MOVE (rock) EFFECTOR)\n"
      "(OPERATIONAL-ERROR MOVE (rock) SERVO-ERROR)\n"
      "(NEEDED MOVE (rock) LOCATION (rock))\n"
      "(ACTION-TYPE STEP (frame) EFFECTOR)\n"
      "(ACTION-TYPE OPEN () EFFECTOR)\n",
      "k.kb");
  EXPECT_TRUE(kb.ok()) << Messages(kb.diagnostics).front();
  core::Parsed<core::PlanLibrary> plans =
      core::ParsePlans("SEARCH = (rock, frame)\nBEGIN\n  STEP(frame)\nEND\n", "p.plan");
  EXPECT_TRUE(plans.ok()) << Messages(plans.diagnostics).front();
  return core::Knowledge{kb.value.value_or(core::KnowledgeBase{}),
                         plans.value.value_or(core::PlanLibrary{})};
}

std::vector<std::string> CheckErrors(const std::string& text) {
  core::Parsed<OutcomeModels> parsed = ParseOutcomeModels(text, "m.kb");
  EXPECT_TRUE(parsed.ok()) << Messages(parsed.diagnostics).front();
  if (!parsed.ok()) return {};
  return Messages(CheckOutcomeModels(*parsed.value, SmallKnowledge()));
}

// A file under a fresh temporary directory, removed with it.
class TempDir {
 public:
  TempDir()
      : path_(std::filesystem::temp_directory_path() /
              ("mend_outcome_test_" + std::to_string(getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }

  std::string Write(const std::string& name, const std::string& text) const {
    const std::string path = (path_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

 private:
  std::filesystem::path path_;
};

//---------------------------------------------------------------------------------------------
// Against the knowledge base and plans

TEST(OutcomeModelCheckTest, TheValidBaseChecks) {
  EXPECT_THAT(CheckErrors(Edited(0, "")), IsEmpty());
  EXPECT_THAT(CheckErrors(Edited(7, "  (RECOVERY LEFT SEARCH (rock FAILURE-HAND) OPEN)")),
              IsEmpty());
}

TEST(OutcomeModelCheckTest, UnknownActionSuggestsTheNearest) {
  EXPECT_THAT(CheckErrors(Edited(2, "  (ACTION MOVX (rock))")),
              ElementsAre("m.kb:2:11: error: action 'MOVX' is not defined in the knowledge "
                          "base; did you mean 'MOVE'?"));
}

TEST(OutcomeModelCheckTest, ActionParametersMustMatchTheKb) {
  EXPECT_THAT(
      CheckErrors(Edited(2, "  (ACTION MOVE (rock frame))")),
      ElementsAre("m.kb:2:11: error: action MOVE takes 1 argument(s) (rock), got 2 (rock frame)"));
}

TEST(OutcomeModelCheckTest, StepsNeedTheRightNumberOfArguments) {
  EXPECT_THAT(CheckErrors(Edited(7, "  (RECOVERY LEFT STEP (rock FAILURE-HAND))")),
              ElementsAre("m.kb:7:18: error: action STEP takes 1 argument (frame), got 2"));
  EXPECT_THAT(CheckErrors(Edited(7, "  (RECOVERY LEFT SEARCH (rock))")),
              ElementsAre("m.kb:7:18: error: plan SEARCH takes 2 arguments (rock, frame), got 1"));
}

TEST(OutcomeModelCheckTest, UnknownStepSuggestsAnActionOrPlan) {
  EXPECT_THAT(CheckErrors(Edited(7, "  (RECOVERY LEFT SERCH (rock FAILURE-HAND))")),
              ElementsAre("m.kb:7:18: error: 'SERCH' is neither an action nor a plan; did you "
                          "mean 'SEARCH'?"));
}

TEST(OutcomeModelCheckTest, AppliesToNamesAFailureReasonOfTheKb) {
  EXPECT_THAT(CheckErrors(Edited(2, "  (ACTION MOVE (rock)) (APPLIES-TO LOCATION SERVO-EROR)")),
              ElementsAre("m.kb:2:45: error: 'SERVO-EROR' is not a failure reason of any action "
                          "in the knowledge base; did you mean 'SERVO-ERROR'?"));
}

//---------------------------------------------------------------------------------------------
// Loading files

TEST(OutcomeModelParserTest, DefaultFilesAreTheSortedShippedModels) {
  const std::vector<std::string> files = DefaultOutcomeModelFiles(MEND_TEST_DATA_DIR);
  EXPECT_TRUE(std::is_sorted(files.begin(), files.end()));
  const std::string dir = DataPath("core/knowledge/outcomes/");
  EXPECT_THAT(files,
              ::testing::IsSupersetOf({dir + "grasp_slide_out.kb", dir + "move_hand_to_grasp.kb"}));
  for (const std::string& f : files) EXPECT_EQ(std::filesystem::path(f).extension(), ".kb");
  EXPECT_THAT(DefaultOutcomeModelFiles("/no/such/dir"), IsEmpty());
}

TEST(OutcomeModelLoadTest, ModelDefinedInTwoFilesIsAnErrorAtTheSecond) {
  TempDir dir;
  const std::string a = dir.Write("a.kb", Edited(0, ""));
  const std::string b = dir.Write("b.kb", "; the same again\n" + Edited(0, ""));
  core::Parsed<OutcomeModels> loaded = LoadOutcomeModelFiles({a, b}, SmallKnowledge());
  EXPECT_FALSE(loaded.ok());
  EXPECT_THAT(Messages(loaded.diagnostics),
              ElementsAre(b +
                          ":2:16: error: outcome model 'M' is defined twice; first defined "
                          "at " +
                          a + ":1:16"));
}

TEST(OutcomeModelLoadTest, MissingFileIsAnErrorNamingIt) {
  core::Parsed<OutcomeModels> loaded =
      LoadOutcomeModelFiles({"/no/such/outcomes.kb"}, SmallKnowledge());
  EXPECT_FALSE(loaded.ok());
  EXPECT_THAT(Messages(loaded.diagnostics),
              ElementsAre("/no/such/outcomes.kb: error: cannot read the file: No such file or "
                          "directory"));
}

TEST(OutcomeModelLoadTest, LoadsAndChecksTheFiles) {
  TempDir dir;
  const std::string a = dir.Write("a.kb", Edited(0, ""));
  const std::string b = dir.Write("b.kb", Edited(2, "  (ACTION MOVX (rock))"));
  core::Parsed<OutcomeModels> good = LoadOutcomeModelFiles({a}, SmallKnowledge());
  ASSERT_TRUE(good.ok()) << Messages(good.diagnostics).front();
  EXPECT_EQ(good.value->models.size(), 1u);
  core::Parsed<OutcomeModels> bad = LoadOutcomeModelFiles({b}, SmallKnowledge());
  EXPECT_FALSE(bad.ok());
  EXPECT_THAT(Messages(bad.diagnostics),
              ElementsAre(b + ":2:11: error: action 'MOVX' is not defined in the knowledge "
                              "base; did you mean 'MOVE'?"));
}

// The shipped files against a kb holding just what they name (the shipped actions.kb is still
// gaining SEARCH-LEFT and friends).
TEST(OutcomeModelLoadTest, ShippedFilesCheckAgainstTheActionsTheyName) {
  core::Parsed<core::KnowledgeBase> kb = core::ParseKnowledgeBase(
      "(ACTION-TYPE LOCATE (rock) SENSOR)\n"
      "(OPERATIONAL-ERROR LOCATE (rock) INACCURACY)\n"
      "(ACTION-TYPE MOVE-HAND-TO-GRASP (rock) EFFECTOR)\n"
      "(NEEDED MOVE-HAND-TO-GRASP (rock) LOCATION (rock))\n"
      "(ACTION-TYPE GRASP (rock) EFFECTOR)\n"
      "(PRECONDITION GRASP (rock) WITHIN-GRASP (rock))\n"
      "(OPERATIONAL-ERROR GRASP (rock) SLIDE-OUT)\n"
      "(ACTION-TYPE OPEN () EFFECTOR)\n"
      "(ACTION-TYPE LOC-ACC (rock) SENSOR)\n"
      "(ACTION-TYPE SEARCH-LEFT (rock frame) EFFECTOR)\n"
      "(ACTION-TYPE SEARCH-RIGHT (rock frame) EFFECTOR)\n"
      "(ACTION-TYPE MOVE-HAND-TO-GRASP-PERPENDICULAR (rock frame) EFFECTOR)\n",
      "k.kb");
  ASSERT_TRUE(kb.ok()) << Messages(kb.diagnostics).front();
  core::Parsed<OutcomeModels> loaded = LoadOutcomeModelFiles(
      DefaultOutcomeModelFiles(MEND_TEST_DATA_DIR), core::Knowledge{*kb.value, {}});
  ASSERT_TRUE(loaded.ok()) << Messages(loaded.diagnostics).front();
  EXPECT_NE(loaded.value->FindByName("MHTG-OUTCOMES"), nullptr);
  EXPECT_EQ(loaded.value->Find("GRASP", "INACCURACY"), loaded.value->FindByName("GRASP-SLIDE-OUT"));
}

}  // namespace
}  // namespace mend::recovery
