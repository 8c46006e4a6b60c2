// Multiple outcome analysis on the shipped outcome models, with tests answered from a script:
// which tests run in which order (Fig 5.5, 5.2.3), what each eliminates, the outcome
// identified, its recovery (Fig 5.7), anomalies (5.2.5) and ambiguities.
#include "recovery/multiple_outcome_analysis.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "recovery/outcome_model_parser.h"
#include "tests/recovery/outcome_model_test_support.h"

namespace mend::recovery {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

const OutcomeModels& Shipped() {
  static const OutcomeModels models = [] {
    OutcomeModels all;
    for (const char* file : {"core/knowledge/outcomes/move_hand_to_grasp.kb",
                             "core/knowledge/outcomes/grasp_slide_out.kb"}) {
      core::Parsed<OutcomeModels> parsed = ParseOutcomeModels(test::ReadData(file), file);
      EXPECT_TRUE(parsed.ok()) << file;
      for (OutcomeModel& model : parsed.value->models) all.models.push_back(std::move(model));
    }
    return all;
  }();
  return models;
}

// Answers from a table; a test not in it gives no reading. Records what was asked.
class ScriptedReader : public OutcomeTestReader {
 public:
  explicit ScriptedReader(std::map<std::string, bool> answers) : answers_(std::move(answers)) {}

  core::TestReading Feedback(std::string_view test) override { return Answer(test, "feedback"); }
  core::TestReading Acquire(std::string_view test) override { return Answer(test, "acquire"); }

  std::vector<std::string> asked;

 private:
  core::TestReading Answer(std::string_view test, const std::string& how) {
    asked.push_back(how + " " + std::string(test));
    const auto it = answers_.find(std::string(test));
    if (it == answers_.end()) return core::TestReading::NoReading("scripted: no reading");
    return core::TestReading::Read(it->second, "scripted");
  }
  std::map<std::string, bool> answers_;
};

OutcomeAnalysis Analyse(const std::string& model, ScriptedReader* reader) {
  const OutcomeModel* found = Shipped().FindByName(model);
  EXPECT_NE(found, nullptr) << model;
  return AnalyseOutcomes(*found, *reader, {"ROCK1"}, "FAILURE-HAND-2");
}

std::vector<std::string> StepTexts(const std::vector<core::Step>& steps) {
  std::vector<std::string> texts;
  for (const core::Step& step : steps) {
    std::string text = step.name;
    for (const std::string& arg : step.args) text += " " + arg;
    texts.push_back(text);
  }
  return texts;
}

const std::map<std::string, bool> kFingerOnRock = {{"HAND-ON-OBJECT", true},
                                                   {"PALM-ON-OBJECT", false},
                                                   {"HAND-ON-GROUND", false},
                                                   {"LEFT-TOUCH-SENSOR", false},
                                                   {"RIGHT-TOUCH-SENSOR", false}};

TEST(MultipleOutcomeAnalysisTest, LeftTouchIsFoundByFeedbackThenTheBumpTests) {
  std::map<std::string, bool> answers = kFingerOnRock;
  answers["CENTRE-BUMP-TEST"] = false;
  answers["LEFT-BUMP-TEST"] = true;
  ScriptedReader reader(answers);
  const OutcomeAnalysis analysis = Analyse("MHTG-OUTCOMES", &reader);
  EXPECT_THAT(reader.asked, ElementsAre("feedback HAND-ON-OBJECT", "feedback PALM-ON-OBJECT",
                                        "feedback HAND-ON-GROUND", "feedback LEFT-TOUCH-SENSOR",
                                        "feedback RIGHT-TOUCH-SENSOR", "acquire CENTRE-BUMP-TEST",
                                        "acquire LEFT-BUMP-TEST"));
  ASSERT_EQ(analysis.tests_run.size(), 7u);
  EXPECT_THAT(analysis.tests_run[0].eliminated,
              ElementsAre("PALM-TOUCH", "IN-GRASP", "OUTSIDE-GRASP"));
  EXPECT_THAT(analysis.tests_run[1].eliminated, IsEmpty());
  EXPECT_THAT(analysis.tests_run[5].eliminated, ElementsAre("DOUBLE-TOUCH"));
  EXPECT_THAT(analysis.tests_run[6].eliminated, ElementsAre("RIGHT-TOUCH"));
  EXPECT_EQ(analysis.result, OutcomeAnalysis::Result::kIdentified);
  EXPECT_EQ(analysis.identified, "LEFT-TOUCH");
  EXPECT_THAT(StepTexts(analysis.recovery), ElementsAre("SEARCH-LEFT ROCK1 FAILURE-HAND-2"));
  EXPECT_EQ(DescribeTests(analysis).substr(0, 67),
            "HAND-ON-OBJECT true (eliminated PALM-TOUCH IN-GRASP OUTSIDE-GRASP);");
}

TEST(MultipleOutcomeAnalysisTest, AnObjectUnderTheClosedFingersIsDoubleTouchAndAGraspAcross) {
  std::map<std::string, bool> answers = kFingerOnRock;
  answers["CENTRE-BUMP-TEST"] = true;
  ScriptedReader reader(answers);
  const OutcomeAnalysis analysis = Analyse("MHTG-OUTCOMES", &reader);
  EXPECT_EQ(analysis.identified, "DOUBLE-TOUCH");
  EXPECT_EQ(reader.asked.back(), "acquire CENTRE-BUMP-TEST");
  EXPECT_THAT(StepTexts(analysis.recovery),
              ElementsAre("MOVE-HAND-TO-GRASP-PERPENDICULAR ROCK1 FAILURE-HAND-2"));
}

TEST(MultipleOutcomeAnalysisTest, NoLeftBumpMeansRightTouchWithoutTheSecondBump) {
  std::map<std::string, bool> answers = kFingerOnRock;
  answers["CENTRE-BUMP-TEST"] = false;
  answers["LEFT-BUMP-TEST"] = false;
  ScriptedReader reader(answers);
  const OutcomeAnalysis analysis = Analyse("MHTG-OUTCOMES", &reader);
  EXPECT_EQ(analysis.identified, "RIGHT-TOUCH");
  EXPECT_EQ(reader.asked.back(), "acquire LEFT-BUMP-TEST");
  EXPECT_THAT(analysis.tests_run.back().eliminated, ElementsAre("LEFT-TOUCH"));
  EXPECT_THAT(StepTexts(analysis.recovery), ElementsAre("SEARCH-RIGHT ROCK1 FAILURE-HAND-2"));
}

TEST(MultipleOutcomeAnalysisTest, OnTheGroundTheTouchTestDecidesAndVisionIsNotNeeded) {
  ScriptedReader in_grasp({{"HAND-ON-OBJECT", false},
                           {"PALM-ON-OBJECT", false},
                           {"HAND-ON-GROUND", true},
                           {"TOUCH-TEST", true}});
  const OutcomeAnalysis held = Analyse("MHTG-OUTCOMES", &in_grasp);
  EXPECT_EQ(held.identified, "IN-GRASP");
  EXPECT_THAT(held.recovery, IsEmpty());  // nothing more: GRASP follows
  // the touch sensors cannot eliminate anything once the touch cases are gone
  EXPECT_THAT(in_grasp.asked, ElementsAre("feedback HAND-ON-OBJECT", "feedback PALM-ON-OBJECT",
                                          "feedback HAND-ON-GROUND", "feedback LEFT-TOUCH-SENSOR",
                                          "feedback RIGHT-TOUCH-SENSOR", "acquire TOUCH-TEST"));
  ScriptedReader outside({{"HAND-ON-OBJECT", false},
                          {"PALM-ON-OBJECT", false},
                          {"HAND-ON-GROUND", true},
                          {"LEFT-TOUCH-SENSOR", false},
                          {"RIGHT-TOUCH-SENSOR", false},
                          {"TOUCH-TEST", false}});
  const OutcomeAnalysis beside = Analyse("MHTG-OUTCOMES", &outside);
  EXPECT_EQ(beside.identified, "OUTSIDE-GRASP");
  EXPECT_THAT(StepTexts(beside.recovery), ElementsAre("LOC-ACC ROCK1", "MOVE-HAND-TO-GRASP ROCK1"));
}

TEST(MultipleOutcomeAnalysisTest, VisionIsUsedWhenOutsideGraspRemainsAfterTheTouchTest) {
  // no reading of the ground test and of TOUCH-TEST: OUTSIDE-GRASP still competes
  ScriptedReader reader({{"HAND-ON-OBJECT", false}, {"PALM-ON-OBJECT", false}, {"VISION", false}});
  const OutcomeAnalysis analysis = Analyse("MHTG-OUTCOMES", &reader);
  EXPECT_EQ(reader.asked[reader.asked.size() - 2], "acquire TOUCH-TEST");
  EXPECT_EQ(reader.asked.back(), "acquire VISION");
  EXPECT_EQ(analysis.identified, "IN-GRASP");
}

TEST(MultipleOutcomeAnalysisTest, AnEmptyCandidateSetIsAnAnomalyWithItsRecord) {
  // fingertips and palm both at the object's top: no catalogued outcome fits
  ScriptedReader reader({{"HAND-ON-OBJECT", true}, {"PALM-ON-OBJECT", true}});
  const OutcomeAnalysis analysis = Analyse("MHTG-OUTCOMES", &reader);
  EXPECT_EQ(analysis.result, OutcomeAnalysis::Result::kAnomaly);
  EXPECT_THAT(analysis.remaining, IsEmpty());
  EXPECT_THAT(analysis.recovery, IsEmpty());
  EXPECT_EQ(analysis.why,
            "anomaly: every outcome was eliminated (PALM-ON-OBJECT true removed the last, "
            "LEFT-TOUCH RIGHT-TOUCH DOUBLE-TOUCH)");
  ASSERT_EQ(analysis.tests_run.size(), 2u);
  EXPECT_THAT(analysis.tests_run[0].eliminated,
              ElementsAre("PALM-TOUCH", "IN-GRASP", "OUTSIDE-GRASP"));
}

TEST(MultipleOutcomeAnalysisTest, AnInformationTestWithoutAReadingLeavesItAmbiguous) {
  ScriptedReader reader(kFingerOnRock);  // the bump tests give no reading
  const OutcomeAnalysis analysis = Analyse("MHTG-OUTCOMES", &reader);
  EXPECT_EQ(analysis.result, OutcomeAnalysis::Result::kAmbiguous);
  EXPECT_THAT(analysis.remaining, ElementsAre("LEFT-TOUCH", "RIGHT-TOUCH", "DOUBLE-TOUCH"));
  EXPECT_EQ(analysis.why,
            "an information-gathering action gave no reading; no test left to tell LEFT-TOUCH, "
            "RIGHT-TOUCH, DOUBLE-TOUCH apart");
}

TEST(MultipleOutcomeAnalysisTest, ThePisvBumpTestFindsTheSideOfASlideOut) {
  ScriptedReader reader({{"PISV-BUMP-TEST", false}});
  const OutcomeAnalysis analysis = Analyse("GRASP-SLIDE-OUT", &reader);
  EXPECT_THAT(reader.asked, ElementsAre("acquire PISV-BUMP-TEST"));
  EXPECT_EQ(analysis.identified, "SLIDE-OUT-NEGATIVE");
  EXPECT_THAT(StepTexts(analysis.recovery),
              ElementsAre("OPEN", "MOVE-HAND-TO-GRASP ROCK1", "GRASP ROCK1"));
  EXPECT_EQ(OutcomeResultName(analysis.result), "identified");
}

}  // namespace
}  // namespace mend::recovery
