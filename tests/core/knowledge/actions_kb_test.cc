// Tests for core/knowledge/actions.kb: every relation of thesis Appendix 1 for each action, and
// the failure reason model of thesis 4.5 and 4.6.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "core/actions/action_library.h"
#include "core/kb/kb_parser.h"
#include "tests/core/test_support.h"

namespace mend::core {
namespace {

using ::testing::HasSubstr;

// One action of Appendix 1: its parameters and its graph's nodes, written as the figure labels
// them (OE, IE, PE/PC, CE, RESULT, FINDS, PROVIDES).
struct AppendixModel {
  std::string action;
  std::vector<std::string> params;
  std::vector<std::pair<std::string, std::string>> relations;
};

const std::vector<AppendixModel>& AppendixOne() {
  static const std::vector<AppendixModel> table = {
      {"LOCATE", {"rock"}, {{"OE", "INACCURACY"}, {"FINDS", "LOCATION(rock)"}}},
      {"LOCATE-RELATIVE-TO-HAND",
       {"rock"},
       {{"PE", "HAND-AT-APPROACH-POINT(rock)"},
        {"IE", "LOCATION(rock)"},
        {"FINDS", "LOCATION(rock)"}}},
      {"MOVE-HAND-TO",
       {"frame"},
       {{"PE", "EMPTY-HAND"},
        {"OE", "SERVO-ERROR"},
        {"OE", "COLLISION"},
        {"RESULT", "HAND-AT(frame)"}}},
      {"MOVE-OBJECT-TO",
       {"rock", "frame"},
       {{"PE", "IN-HAND(rock)"},
        {"OE", "SERVO-ERROR"},
        {"OE", "COLLISION"},
        {"RESULT", "HAND-AT(frame)"}}},
      {"APPROACH",
       {"rock"},
       {{"OE", "SERVO-ERROR"},
        {"OE", "COLLISION"},
        {"IE", "LOCATION(rock)"},
        {"RESULT", "HAND-AT-APPROACH-POINT(rock)"}}},
      {"MOVE-HAND-TO-GRASP",
       {"rock"},
       {{"OE", "SERVO-ERROR"},
        {"OE", "COLLISION"},
        {"IE", "LOCATION(rock)"},
        {"CE", "GRASPABLE(rock)"},
        {"PE", "EMPTY-HAND"},
        {"PE", "OPEN-HAND"},
        {"RESULT", "WITHIN-GRASP(rock)"}}},
      {"TRANSPORT",
       {"rock", "station"},
       {{"OE", "SERVO-ERROR"},
        {"OE", "COLLISION"},
        {"OE", "PROPPED(rock)"},
        {"CE", "MOVABLE(rock)"},
        {"PE", "IN-HAND(rock)"},
        {"PE", "NOT-AT(?r, station)"},
        {"RESULT", "IN-CONTACT(rock, station)"},
        {"RESULT", "NOT-AT(rock, ?s)"}}},
      {"CLOSE-UNTIL-TOUCH",
       {"rock"},
       {{"PE", "WITHIN-GRASP(rock)"}, {"RESULT", "TOUCHING-HAND(rock)"}}},
      {"GRASP",
       {"rock"},
       {{"OE", "SLIDE-OUT"},
        {"PE", "WITHIN-GRASP(rock)"},
        {"RESULT", "IN-HAND(rock)"},
        {"RESULT", "TOUCHING-HAND(rock)"}}},
      {"OPEN", {}, {{"RESULT", "OPEN-HAND"}}},
      {"LETGO",
       {"rock", "station"},
       {{"PE", "IN-CONTACT(rock, station)"},
        {"PE", "TOUCHING-HAND(rock)"},
        {"RESULT", "AT(rock, station)"},
        {"RESULT", "EMPTY-HAND"},
        {"RESULT", "OPEN-HAND"},
        {"PROVIDES", "LOCATION(rock)"}}},
  };
  return table;
}

// Our actions beyond Appendix 1 (each a CHOICE commented in actions.kb), in the same notation:
// every relation each has.
// The failure model of each MOA recovery action.
const std::vector<std::pair<std::string, std::string>> kMoaRecovery = {
    {"OE", "SERVO-ERROR"},
    {"IE", "LOCATION(rock)"},
    {"PE", "EMPTY-HAND"},
    {"PE", "OPEN-HAND"},
    {"RESULT", "WITHIN-GRASP(rock)"}};

const std::vector<AppendixModel>& Additions() {
  static const std::vector<AppendixModel> table = {
      {"LIFT",
       {"rock"},
       {{"OE", "SERVO-ERROR"},
        {"OE", "COLLISION"},
        {"OE", "SLIDE-OUT"},
        {"CE", "MOVABLE(rock)"},
        {"PE", "IN-HAND(rock)"},
        {"PE", "WITHIN-GRASP(rock)"},
        {"RESULT", "OFF-SUPPORT(rock)"}}},
      // the recoveries of multiple outcome analysis (Fig 5.7)
      {"SEARCH-LEFT", {"rock", "frame"}, kMoaRecovery},
      {"SEARCH-RIGHT", {"rock", "frame"}, kMoaRecovery},
      {"MOVE-HAND-TO-GRASP-PERPENDICULAR",
       {"rock", "frame"},
       {{"OE", "SERVO-ERROR"},
        {"OE", "ROLL-LIMIT"},
        {"IE", "LOCATION(rock)"},
        {"PE", "EMPTY-HAND"},
        {"PE", "OPEN-HAND"},
        {"RESULT", "WITHIN-GRASP(rock)"}}},
      // the correction of its ROLL-LIMIT: the other quarter turn
      {"MOVE-HAND-TO-GRASP-OTHER-PERPENDICULAR", {"rock", "frame"}, kMoaRecovery},
  };
  return table;
}

// The relations the shipped model has, in the same notation.
std::set<std::pair<std::string, std::string>> Relations(const ActionModel& model) {
  std::set<std::pair<std::string, std::string>> relations;
  const std::map<FailureKind, std::string> label = {{FailureKind::kOperational, "OE"},
                                                    {FailureKind::kInformation, "IE"},
                                                    {FailureKind::kPrecondition, "PE"},
                                                    {FailureKind::kConstraint, "CE"}};
  for (const FailureReason& r : model.failure_reasons)
    relations.insert({label.at(r.kind), ToString(r.what)});
  for (const Proposition& p : model.results) relations.insert({"RESULT", ToString(p)});
  for (const Proposition& p : model.finds) relations.insert({"FINDS", ToString(p)});
  for (const Proposition& p : model.provides) relations.insert({"PROVIDES", ToString(p)});
  return relations;
}

const KnowledgeBase& Kb() {
  return test::ShippedKnowledge().kb;
}

// The text of the shipped actions.kb, comments included.
std::string KbText() {
  std::ifstream in(test::DataDir() + "/core/knowledge/actions.kb");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ActionsKbTest, EveryActionOfAppendixOneHasEveryRelationItLists) {
  // the kb's actions are Appendix 1's and our additions, no others
  std::set<std::string> expected_names;
  for (const AppendixModel& model : AppendixOne()) expected_names.insert(model.action);
  for (const AppendixModel& model : Additions()) {
    EXPECT_EQ(expected_names.count(model.action), 0u) << model.action;
    expected_names.insert(model.action);
  }
  const std::vector<std::string> names = Kb().ActionNames();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), expected_names);
  ASSERT_EQ(names.size(), AppendixOne().size() + Additions().size());
  for (const AppendixModel& expected : AppendixOne()) {
    SCOPED_TRACE(expected.action);
    const ActionModel* model = Kb().FindAction(expected.action);
    ASSERT_NE(model, nullptr);
    EXPECT_EQ(model->params, expected.params);
    const auto relations = Relations(*model);
    for (const auto& relation : expected.relations) {
      EXPECT_EQ(relations.count(relation), 1u) << relation.first << " " << relation.second;
    }
  }
}

TEST(ActionsKbTest, AdditionsBeyondAppendixOneAreTheCommentedChoices) {
  // 3.5's (UNVERIFIED NODE-C GRASPABLE (ROCK)) and 3.4.1 (1c)'s empty-hand check
  EXPECT_NE(Kb().FindAction("GRASP")->FindReason(FailureKind::kConstraint, {"GRASPABLE", {"rock"}}),
            nullptr);
  EXPECT_NE(Kb().FindAction("APPROACH")->FindReason(FailureKind::kPrecondition, {"EMPTY-HAND", {}}),
            nullptr);
  std::size_t extra = 0;
  for (const AppendixModel& expected : AppendixOne()) {
    extra += Relations(*Kb().FindAction(expected.action)).size() - expected.relations.size();
  }
  EXPECT_EQ(extra, 2u);
  // our actions: exactly the relations listed, each introduced by a comment marking it CHOICE
  const std::string text = KbText();
  for (const AppendixModel& expected : Additions()) {
    SCOPED_TRACE(expected.action);
    const ActionModel* model = Kb().FindAction(expected.action);
    ASSERT_NE(model, nullptr);
    EXPECT_EQ(model->params, expected.params);
    const std::set<std::pair<std::string, std::string>> listed(expected.relations.begin(),
                                                               expected.relations.end());
    EXPECT_EQ(Relations(*model), listed);
    const std::string banner = "\n; " + expected.action + "(";
    const std::size_t comment = text.find(banner);
    const std::size_t definition = text.find("\n(ACTION-TYPE " + expected.action + " (");
    ASSERT_NE(comment, std::string::npos);
    ASSERT_NE(definition, std::string::npos);
    ASSERT_LT(comment, definition);
    const std::string block = text.substr(comment + 1, definition - comment);
    EXPECT_THAT(block, HasSubstr("CHOICE: not in the thesis"));
    EXPECT_THAT(block, ::testing::Not(HasSubstr("\n(")));  // the comment right above it
  }
  // LIFT's failure reason model, after TRANSPORT's (actions.kb)
  const ActionModel& lift = *Kb().FindAction("LIFT");
  EXPECT_EQ(lift.type, ActionType::kEffector);
  const FailureReason& servo = *lift.FindReason(FailureKind::kOperational, {"SERVO-ERROR", {}});
  ASSERT_EQ(servo.to_correct.size(), 1u);
  EXPECT_EQ(servo.to_correct[0].name, "LIFT");
  const FailureReason& in_hand =
      *lift.FindReason(FailureKind::kPrecondition, {"IN-HAND", {"rock"}});
  ASSERT_EQ(in_hand.undo_steps.size(), 1u);
  EXPECT_EQ(in_hand.undo_steps[0].name, "OPEN");
  ASSERT_EQ(in_hand.redo_steps.size(), 1u);
  EXPECT_EQ(in_hand.redo_steps[0].name, "LIFT");
  const FailureReason& movable = *lift.FindReason(FailureKind::kConstraint, {"MOVABLE", {"rock"}});
  EXPECT_EQ(movable.decider, DeciderClass::kSimple);
  EXPECT_GT(movable.severity, in_hand.severity);
}

TEST(ActionsKbTest, ActionTypesSeparateTheEyeFromTheArm) {
  for (const std::string& name : Kb().ActionNames()) {
    const bool eye = name == "LOCATE" || name == "LOCATE-RELATIVE-TO-HAND";
    EXPECT_EQ(Kb().FindAction(name)->type, eye ? ActionType::kSensor : ActionType::kEffector)
        << name;
  }
}

TEST(ActionsKbTest, FailureReasonModelOfThesisSection45) {
  const ActionModel& mhtg = *Kb().FindAction("MOVE-HAND-TO-GRASP");
  const FailureReason& servo = *mhtg.FindReason(FailureKind::kOperational, {"SERVO-ERROR", {}});
  ASSERT_EQ(servo.to_correct.size(), 1u);
  EXPECT_EQ(servo.to_correct[0].name, "MHTG-REC-PLAN1");
  EXPECT_EQ(servo.decider, DeciderClass::kSimple);  // 5.5
  const FailureReason& location =
      *mhtg.FindReason(FailureKind::kInformation, {"LOCATION", {"rock"}});
  EXPECT_TRUE(location.CanGoUntriggered());  // (PTRIG (NEEDED MHTG ...) NTRIG)
  EXPECT_EQ(location.decider, DeciderClass::kComplex);
  EXPECT_TRUE(location.undo_steps.empty());  // NULL-PLAN
  ASSERT_EQ(location.redo_steps.size(), 1u);
  EXPECT_EQ(location.redo_steps[0].name, "MOVE-HAND-TO-GRASP");
  const FailureReason& inaccuracy =
      *Kb().FindAction("LOCATE")->FindReason(FailureKind::kOperational, {"INACCURACY", {}});
  EXPECT_TRUE(inaccuracy.CanGoUntriggered());
  ASSERT_EQ(inaccuracy.to_correct.size(), 1u);
  EXPECT_EQ(inaccuracy.to_correct[0].name, "LOC-ACC");
  const ActionModel& grasp = *Kb().FindAction("GRASP");
  const FailureReason& within =
      *grasp.FindReason(FailureKind::kPrecondition, {"WITHIN-GRASP", {"rock"}});
  EXPECT_EQ(within.undo_steps.at(0).name, "OPEN");
  EXPECT_EQ(within.redo_steps.at(0).name, "GRASP");
  // 4.6.4: the precondition error of GRASP is the preferred explanation over SLIDE-OUT
  EXPECT_GT(within.severity,
            grasp.FindReason(FailureKind::kOperational, {"SLIDE-OUT", {}})->severity);
}

TEST(ActionsKbTest, EveryOperationalErrorHasCorrectiveStepsAndEveryOtherErrorUndoAndRedo) {
  for (const std::string& name : Kb().ActionNames()) {
    for (const FailureReason& reason : Kb().FindAction(name)->failure_reasons) {
      SCOPED_TRACE(name + " " + ToString(reason.what));
      EXPECT_GT(reason.severity, 0);
      if (reason.kind == FailureKind::kOperational) {
        EXPECT_FALSE(reason.to_correct.empty());
      }
      if (reason.kind == FailureKind::kPrecondition || reason.kind == FailureKind::kInformation) {
        EXPECT_FALSE(reason.redo_steps.empty());
      }
      if (reason.kind == FailureKind::kConstraint) {
        EXPECT_TRUE(reason.to_correct.empty() && reason.undo_steps.empty());
      }
    }
  }
}

TEST(ActionsKbTest, TheJplLibraryHasRoutinesForEveryModelledAction) {
  EXPECT_TRUE(ActionLibrary::Jpl().Mismatches(Kb()).empty());
}

TEST(ActionsKbTest, AMismatchedLibraryIsReported) {
  const Parsed<KnowledgeBase> kb = ParseKnowledgeBase(
      "(ACTION-TYPE OPEN (x) EFFECTOR)\n(ACTION-TYPE WAVE () EFFECTOR)\n", "t.kb");
  ASSERT_TRUE(kb.ok());
  const std::vector<std::string> problems = ActionLibrary::Jpl().Mismatches(*kb.value);
  EXPECT_THAT(problems, ::testing::Contains("action WAVE has a model but no routines"));
  EXPECT_THAT(problems,
              ::testing::Contains(
                  "action OPEN has 1 parameter(s) in the knowledge base but its routines take 0"));
  EXPECT_THAT(problems, ::testing::Contains("routines GRASP have no model"));
}

}  // namespace
}  // namespace mend::core
