// Tests for recovery/failure_tree_builder.cc.
#include "recovery/failure_tree_builder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/kb/kb_parser.h"
#include "recovery/explanation.h"
#include "tests/recovery/recovery_test_support.h"

namespace mend::recovery {
namespace {

using core::Completion;
using core::FailureSource;
using core::NodeFailure;
using test::ChainText;
using ::testing::ElementsAre;

std::vector<std::string> Eliminated(const FailureTree& tree) {
  std::vector<std::string> out;
  for (const Elimination& e : tree.eliminated) {
    out.push_back(std::string(FailureTypeName(e.type)) + " " + e.reason + ": " + e.why);
  }
  return out;
}

std::vector<std::string> Live(const FailureTree& tree) {
  std::vector<std::string> out;
  for (const FailureNode& node : tree.failures) {
    if (!node.pruned) out.push_back(std::string(FailureTypeName(node.type)) + " " + node.reason);
  }
  return out;
}

const NodeFailure kTolerance{FailureSource::kCompletionMessage, Completion::kToleranceExceeded,
                             "TOLERANCE-EXCEEDED", ""};
const NodeFailure kSaturation{FailureSource::kCompletionMessage, Completion::kSaturation,
                              "SATURATION", ""};
const NodeFailure kGraspMissed{FailureSource::kPostcondition, Completion::kCompleted,
                               "IN-HAND(ROCK1)", "the fingers closed on nothing: no touch"};

const std::vector<core::ActionCall> kPickup = {{"LOCATE", {"ROCK1"}, ""},
                                               {"OPEN", {}, ""},
                                               {"MOVE-HAND-TO-GRASP", {"ROCK1"}, ""},
                                               {"GRASP", {"ROCK1"}, ""}};

struct Analysis {
  core::ExecutionTrace trace;
  core::WorldModel world = test::WorldWithRock("ROCK1", {0.5, 0, 0.02});
  std::vector<core::PrimitiveReply> replies;
  core::ActionLibrary actions = core::ActionLibrary::Jpl();

  FailureTree Build(const core::KnowledgeBase& kb, int failed) {
    return BuildFailureTree(
        {kb, actions, trace, failed, *trace.Find(failed)->failure, replies, world});
  }
};

TEST(FailureTreeBuilderTest, VerifiedPreconditionsAndConstraintsAreEliminated) {  // Fig 4.6
  Analysis a;
  a.trace = test::MakeTrace(kPickup, 2, kTolerance);
  a.replies = {test::MoveReply({0.5, 0, 0.02}, {0.5, 0.015, 0.02}, Completion::kToleranceExceeded)};
  const FailureTree tree = a.Build(test::ShippedKnowledge().kb, 2);
  EXPECT_THAT(Live(tree), ElementsAre("goal WITHIN-GRASP(ROCK1)", "operational SERVO-ERROR"));
  const std::string fra = "TOLERANCE-EXCEEDED without SATURATION: SERVO-ERROR";
  EXPECT_THAT(Eliminated(tree),
              ElementsAre("precondition EMPTY-HAND: verified before NODE-C ran",
                          "precondition OPEN-HAND: verified before NODE-C ran",
                          "constraint GRASPABLE(ROCK1): verified before NODE-C ran",
                          "information LOCATION(ROCK1): unlikely: " + fra,
                          "operational COLLISION: ruled out by the FRA-ROUTINE: " + fra));
}

TEST(FailureTreeBuilderTest, AnUnverifiedConstraintIsKeptUntilTheFraRulesItOut) {
  Analysis a;
  a.trace = test::MakeTrace(kPickup, 2, kSaturation);
  a.trace.MarkUnverified(2, {core::FailureKind::kConstraint, {"GRASPABLE", {"ROCK1"}}});
  core::LocateResult wide;  // as wide as the open hand: NOT-GRASPABLE stays possible
  wide.location = {0.5, 0, 0.04};
  wide.width = 0.08;
  wide.height = 0.08;
  a.world.RecordLocation("ROCK1", wide, "LOCATE");
  a.replies = {test::MoveReply({0.5, 0, 0.04}, {0.5, 0, 0.1}, Completion::kSaturation)};
  const FailureTree tree = a.Build(test::ShippedKnowledge().kb, 2);
  EXPECT_THAT(Live(tree), ElementsAre("goal WITHIN-GRASP(ROCK1)", "constraint GRASPABLE(ROCK1)",
                                      "information LOCATION(ROCK1)", "operational INACCURACY"));
  // severity 4 (constraint) outranks 2 (information)
  const ExplanationChoice choice = ChooseExplanation(tree);
  ASSERT_TRUE(choice.chosen.has_value());
  EXPECT_THAT(ChainText(*choice.chosen),
              ElementsAre("goal WITHIN-GRASP(ROCK1) @ MOVE-HAND-TO-GRASP(ROCK1)",
                          "constraint GRASPABLE(ROCK1) @ MOVE-HAND-TO-GRASP(ROCK1)"));
  ASSERT_EQ(choice.alternatives.size(), 1u);
}

TEST(FailureTreeBuilderTest, InformationNoEarlierActionProvidedIsAnInitialInformationError) {
  Analysis a;  // the plan starts without LOCATE: ROCK1's location was given with the world
  a.trace = test::MakeTrace({kPickup[1], kPickup[2]}, 1, kSaturation);
  a.replies = {test::MoveReply({0.5, 0, 0.02}, {0.5, 0, 0.06}, Completion::kSaturation)};
  const FailureTree tree = a.Build(test::ShippedKnowledge().kb, 1);
  EXPECT_THAT(Live(tree),
              ElementsAre("goal WITHIN-GRASP(ROCK1)", "initial-information LOCATION(ROCK1)"));
  EXPECT_EQ(tree.actions.size(), 1u);
  const ExplanationChoice choice = ChooseExplanation(tree);
  ASSERT_TRUE(choice.chosen.has_value());
  EXPECT_THAT(ChainText(*choice.chosen),
              ElementsAre("goal WITHIN-GRASP(ROCK1) @ MOVE-HAND-TO-GRASP(ROCK1)",
                          "initial-information LOCATION(ROCK1) @ MOVE-HAND-TO-GRASP(ROCK1)"));
}

TEST(FailureTreeBuilderTest, EarlierActionsContributeOnlyReasonsThatCanGoUntriggered) {
  Analysis a;  // 4.6.4
  a.trace = test::MakeTrace(kPickup, 3, kGraspMissed);
  a.trace.MarkUnverified(3, {core::FailureKind::kPrecondition, {"WITHIN-GRASP", {"ROCK1"}}});
  a.trace.MarkUnverified(3, {core::FailureKind::kConstraint, {"GRASPABLE", {"ROCK1"}}});
  a.trace.MarkUnverified(2, {core::FailureKind::kConstraint, {"GRASPABLE", {"ROCK1"}}});
  core::ArmFeedback closed;  // the fingers closed on nothing
  a.world.UpdateHand(closed);
  const FailureTree tree = a.Build(test::ShippedKnowledge().kb, 3);
  ASSERT_EQ(tree.actions.size(), 3u);
  EXPECT_EQ(tree.actions[1].call_text, "MOVE-HAND-TO-GRASP(ROCK1)");
  EXPECT_EQ(tree.links[2].kind, LinkKind::kNab);  // WITHIN-GRASP never achieved by MHTG
  EXPECT_EQ(tree.links[4].kind, LinkKind::kIpb);  // LOCATION incorrectly provided by LOCATE
  // MHTG completed: only its LOCATION error could have gone untriggered (PTRIG NTRIG)
  EXPECT_THAT(
      Eliminated(tree),
      ElementsAre(
          "precondition EMPTY-HAND: verified before NODE-C ran",
          "precondition OPEN-HAND: verified before NODE-C ran",
          "constraint GRASPABLE(ROCK1): it would have triggered when NODE-C ran (PTRIG "
          "SATURATION)",
          "operational SERVO-ERROR: it would have triggered when NODE-C ran (PTRIG "
          "TOLERANCE-EXCEEDED, SATURATION)",
          "operational COLLISION: it would have triggered when NODE-C ran (PTRIG "
          "SATURATION)",
          "constraint GRASPABLE(ROCK1): ruled out by the FRA-ROUTINE: the fingers closed on "
          "nothing (separation 0.0 mm): nothing too wide was between them"));
  EXPECT_THAT(Live(tree), ElementsAre("goal IN-HAND(ROCK1)", "precondition WITHIN-GRASP(ROCK1)",
                                      "information LOCATION(ROCK1)", "operational INACCURACY",
                                      "operational SLIDE-OUT"));
}

// Fig 4.2 in a knowledge base of its own: TAKE needs NEAR, achieved by REACH, which needs the
// LOCATION that SEE finds. SEE's only failure would have triggered; so REACH cannot have gone
// wrong through LOCATION, and TAKE not through NEAR.
constexpr char kFigure42Kb[] = R"(
(ACTION-TYPE SEE (rock) SENSOR)
(OPERATIONAL-ERROR SEE (rock) GLARE)
(FINDS SEE (rock) LOCATION (rock))
(PTRIG (OPERATIONAL-ERROR SEE (rock) GLARE) %s)
(ACTION-TYPE REACH (rock) EFFECTOR)
(NEEDED REACH (rock) LOCATION (rock))
(RESULT REACH (rock) NEAR (rock))
(PTRIG (NEEDED REACH (rock) LOCATION (rock)) NTRIG)
(ACTION-TYPE TAKE (rock) EFFECTOR)
(PRECONDITION TAKE (rock) NEAR (rock))
(OPERATIONAL-ERROR TAKE (rock) SLIP)
(RESULT TAKE (rock) HELD (rock))
)";

core::KnowledgeBase Figure42Kb(const char* glare_trigger) {
  char text[1024];
  std::snprintf(text, sizeof text, kFigure42Kb, glare_trigger);
  core::Parsed<core::KnowledgeBase> kb = core::ParseKnowledgeBase(text, "fig42.kb");
  EXPECT_TRUE(kb.ok()) << (kb.diagnostics.empty() ? "" : kb.diagnostics[0].message);
  return kb.ok() ? *kb.value : core::KnowledgeBase{};
}

core::ExecutionTrace Figure42Trace() {
  core::ExecutionTrace trace = test::MakeTrace(
      {{"SEE", {"ROCK1"}, ""}, {"REACH", {"ROCK1"}, ""}, {"TAKE", {"ROCK1"}, ""}}, 2,
      {FailureSource::kPostcondition, Completion::kCompleted, "HELD(ROCK1)", ""});
  trace.MarkUnverified(2, {core::FailureKind::kPrecondition, {"NEAR", {"ROCK1"}}});
  return trace;
}

TEST(FailureTreeBuilderTest, HistoryRemovesChainsThroughActionsThatCouldNotHaveFailed) {
  Analysis a;
  a.actions = core::ActionLibrary{};  // no FRA-ROUTINEs: nothing pruned by manifestation
  a.trace = Figure42Trace();
  const core::KnowledgeBase kb = Figure42Kb("TOLERANCE-EXCEEDED");
  const FailureTree tree = a.Build(kb, 2);
  EXPECT_EQ(tree.fra_rationale, "FRA-ROUTINE of TAKE not implemented: no pruning by manifestation");
  EXPECT_THAT(Live(tree), ElementsAre("goal HELD(ROCK1)", "operational SLIP"));
  ASSERT_EQ(tree.failures.size(), 4u);
  EXPECT_EQ(tree.failures[1].reason, "NEAR(ROCK1)");
  EXPECT_EQ(tree.failures[1].pruned_why,
            "never achieved by NODE-B REACH(ROCK1), none of whose failures is possible");
  EXPECT_EQ(tree.failures[2].pruned_why,
            "incorrectly provided by NODE-A SEE(ROCK1), which has no failure that could have "
            "gone untriggered");
  EXPECT_THAT(Eliminated(tree),
              ElementsAre("operational GLARE: it would have triggered when NODE-A ran (PTRIG "
                          "TOLERANCE-EXCEEDED)"));
  ASSERT_EQ(Explanations(tree).size(), 1u);
}

TEST(FailureTreeBuilderTest, AnUntriggerableEarlierFailureKeepsTheWholeChain) {
  Analysis a;
  a.actions = core::ActionLibrary{};
  a.trace = Figure42Trace();
  const core::KnowledgeBase kb = Figure42Kb("NTRIG");
  const FailureTree tree = a.Build(kb, 2);
  const std::vector<Explanation> explanations = Explanations(tree);
  ASSERT_EQ(explanations.size(), 2u);
  EXPECT_THAT(
      ChainText(explanations[0]),
      ElementsAre("goal HELD(ROCK1) @ TAKE(ROCK1)", "precondition NEAR(ROCK1) @ TAKE(ROCK1)",
                  "information LOCATION(ROCK1) @ REACH(ROCK1)", "operational GLARE @ SEE(ROCK1)"));
  EXPECT_THAT(ChainText(explanations[1]),
              ElementsAre("goal HELD(ROCK1) @ TAKE(ROCK1)", "operational SLIP @ TAKE(ROCK1)"));
}

TEST(FailureTreeBuilderTest, AFalseConstraintIsTheOnlyReasonAndTheFraIsNotAsked) {
  Analysis a;
  a.trace = test::MakeTrace(kPickup, 2,
                            {FailureSource::kConstraint, Completion::kCompleted, "GRASPABLE(ROCK1)",
                             "estimated width exceeds the maximum separation"});
  const FailureTree tree = a.Build(test::ShippedKnowledge().kb, 2);
  EXPECT_THAT(Live(tree), ElementsAre("goal WITHIN-GRASP(ROCK1)", "constraint GRASPABLE(ROCK1)"));
  EXPECT_TRUE(tree.eliminated.empty());
}

TEST(FailureTreeBuilderTest, AnUnknownFailedNodeIsAnError) {
  Analysis a;
  a.trace = test::MakeTrace(kPickup, 2, kTolerance);
  EXPECT_THROW(BuildFailureTree({test::ShippedKnowledge().kb, a.actions, a.trace, 42, kTolerance,
                                 a.replies, a.world}),
               std::invalid_argument);
}

}  // namespace
}  // namespace mend::recovery
