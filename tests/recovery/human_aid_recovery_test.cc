// RECOVERY ... HUMAN-AID (issue 21, section 3): an outcome the model names but MEND cannot
// recover from. Read and written back, an error when it does not stand alone, a recovery class
// of its own, and an identification of it ends recovery planning with a request for aid.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/knowledge_loader.h"
#include "recovery/bayes_outcome_analysis.h"
#include "recovery/moa_recovery_handler.h"
#include "recovery/outcome_belief.h"
#include "recovery/outcome_model_parser.h"
#include "recovery/outcome_model_writer.h"
#include "tests/recovery/outcome_model_test_support.h"

namespace mend::recovery {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// DOUBLE and LONG read alike on F; only PROBE tells them apart, and LONG asks for aid.
std::string ModelText(const std::string& long_recovery = "HUMAN-AID") {
  return "(OUTCOME-MODEL T\n"
         "  (ACTION MOVE-HAND-TO-GRASP (rock))\n"
         "  (OUTCOMES DOUBLE LONG NONE)\n"
         "  (FEEDBACK F 1 1 -1)\n"
         "  (READINGS F 95/100 95/100 2/100)\n"
         "  (ACQUIRE PROBE 7 1 -1 0)\n"
         "  (READINGS PROBE 99/100 1/100 50/100)\n"
         "  (RECOVERY DOUBLE MOVE-HAND-TO-GRASP-PERPENDICULAR (rock))\n"
         "  (RECOVERY LONG " +
         long_recovery +
         ")\n"
         "  (RECOVERY NONE NULL-PLAN)\n"
         "  (FREQUENCIES 40 50 10))\n";
}

class Scripted : public OutcomeTestReader {
 public:
  explicit Scripted(bool probe) : probe_(probe) {}
  core::TestReading Feedback(std::string_view) override {
    return core::TestReading::Read(true, "scripted");
  }
  core::TestReading Acquire(std::string_view) override {
    return core::TestReading::Read(probe_, "scripted");
  }

 private:
  bool probe_;
};

OutcomeModel Model() {
  core::Parsed<OutcomeModels> parsed = ParseOutcomeModels(ModelText(), "t.kb");
  EXPECT_TRUE(parsed.ok()) << test::Messages(parsed.diagnostics).front();
  return parsed.ok() ? parsed.value->models.front() : OutcomeModel{};
}

TEST(HumanAidRecovery, IsReadAndWrittenBack) {
  const OutcomeModel model = Model();
  ASSERT_NE(model.RecoveryOf("LONG"), nullptr);
  EXPECT_TRUE(model.RecoveryOf("LONG")->human_aid);
  EXPECT_TRUE(model.RecoveryOf("LONG")->steps.empty());
  EXPECT_FALSE(model.RecoveryOf("NONE")->human_aid);
  const std::string written = OutcomeModelText(model);
  EXPECT_THAT(written, HasSubstr("(RECOVERY LONG HUMAN-AID)"));
  EXPECT_THAT(written, HasSubstr("(RECOVERY NONE NULL-PLAN)"));
  const core::Parsed<OutcomeModels> again = ParseOutcomeModels(written, "w.kb");
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(again.value->models.front().RecoveryOf("LONG")->human_aid);
}

TEST(HumanAidRecovery, StandsAlone) {
  EXPECT_THAT(
      test::Messages(
          ParseOutcomeModels(ModelText("HUMAN-AID SEARCH-LEFT (rock)"), "t.kb").diagnostics),
      ElementsAre("t.kb:9:18: error: HUMAN-AID stands alone: it means ask a person"));
}

TEST(HumanAidRecovery, IsARecoveryClassOfItsOwnNotNullPlan) {
  // LONG (HUMAN-AID) and NONE (NULL-PLAN) both have no steps, yet recover differently
  EXPECT_THAT(RecoveryClasses(Model()), ElementsAre(0, 1, 2));
  EXPECT_EQ(RecoveryKey(*Model().RecoveryOf("LONG")), "HUMAN-AID");
  EXPECT_EQ(RecoveryKey(*Model().RecoveryOf("NONE")), "");
}

TEST(HumanAidRecovery, IdentifyingItEndsRecoveryPlanningWithARequestForAid) {
  const OutcomeModel model = Model();
  Scripted long_one(false);  // PROBE false: LONG
  const OutcomeAnalysis analysis =
      AnalyseOutcomesBayes(model, long_one, {"ROCK1"}, "FAILURE-HAND-3", BayesOptions{});
  ASSERT_EQ(analysis.result, OutcomeAnalysis::Result::kIdentified) << analysis.why;
  EXPECT_EQ(analysis.identified, "LONG");
  EXPECT_TRUE(analysis.human_aid);
  const PatchPlan patch = OutcomePatch(analysis, core::Knowledge{});
  EXPECT_FALSE(patch.ok);
  EXPECT_THAT(patch.why, HasSubstr("LONG identified, whose recovery is HUMAN-AID"));
  // PROBE true: DOUBLE, whose recovery is steps
  Scripted double_one(true);
  const OutcomeAnalysis other =
      AnalyseOutcomesBayes(model, double_one, {"ROCK1"}, "FAILURE-HAND-3", BayesOptions{});
  EXPECT_EQ(other.identified, "DOUBLE");
  EXPECT_FALSE(other.human_aid);
}

}  // namespace
}  // namespace mend::recovery
