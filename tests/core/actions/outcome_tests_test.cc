// MOVE-HAND-TO-GRASP's information-gathering actions started from the hand at the failure
// (MoaInput::from_failure_hand, the probabilistic MOA): the primitives they send, through a
// gatherer that moves the believed hand where it is told.
#include "core/actions/outcome_tests.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace mend::core {
namespace {

constexpr double kMax = 0.13, kAtFailure = 0.125;

// Completes every primitive: a MOVETO puts the hand at its frame, a SEPARATE the fingers at
// its width; the world model follows. Records "MOVETO z=0.123" and "SEPARATE 0.130".
class FollowingGatherer : public InformationGatherer {
 public:
  explicit FollowingGatherer(WorldModel* world) : world_(world) {}
  PrimitiveReply Acquire(const Primitive& primitive) override {
    PrimitiveReply reply;
    reply.request = primitive;
    ArmFeedback& arm = reply.arm;
    arm.hand = world_->hand().frame;
    arm.finger_separation = world_->hand().finger_separation;
    char text[64];
    if (primitive.kind == PrimitiveKind::kMoveTo) {
      arm.hand = primitive.frame;
      std::snprintf(text, sizeof text, "MOVETO z=%.3f", primitive.frame.position[2]);
    } else if (primitive.kind == PrimitiveKind::kSeparate) {
      arm.finger_separation = primitive.width;
      std::snprintf(text, sizeof text, "SEPARATE %.4f", primitive.width);
    } else {
      std::snprintf(text, sizeof text, "other");
    }
    sent.emplace_back(text);
    arm.planned = arm.hand;
    world_->UpdateHand(arm);
    return reply;
  }
  std::vector<std::string> sent;

 private:
  WorldModel* world_;
};

std::string MoveToHeight(double z) {
  char text[32];
  std::snprintf(text, sizeof text, "MOVETO z=%.3f", z);
  return text;
}

class FromTheFailureHand : public ::testing::Test {
 protected:
  void SetUp() override {
    world_.SetMaxSeparation(kMax);
    failure_.position = {0.6, 0, 0.10};
    failure_.approach = {0, 0, -1};
    failure_.sliding = {0, 1, 0};
    MoveHand(failure_, kAtFailure);
    LocateResult rock;
    rock.location = {0.6, 0, 0.04};
    rock.grasp_direction = {0, 1, 0};
    rock.width = 0.08;
    rock.height = 0.08;
    rock.support_level = 0;
    world_.RecordLocation("ROCK1", rock, "LOCATE");
  }

  void MoveHand(const HandFrame& frame, double separation) {
    ArmFeedback feedback;
    feedback.hand = frame;
    feedback.planned = frame;
    feedback.finger_separation = separation;
    world_.UpdateHand(feedback);
  }

  std::vector<std::string> Run(const std::string& test, bool from_failure_hand) {
    FollowingGatherer gatherer(&world_);
    const MoaInput input{call_, replies_, failure_, failure, from_failure_hand, kAtFailure};
    RunHandToGraspInformationTest(test, input, gatherer, &world_, tuning_);
    return gatherer.sent;
  }

  WorldModel world_;
  HandFrame failure_;
  ActionTuning tuning_;
  const ActionCall call_{"MOVE-HAND-TO-GRASP", {"ROCK1"}, ""};
  const std::vector<PrimitiveReply> replies_{};
  const NodeFailure failure{FailureSource::kCompletionMessage, Completion::kSaturation, "", ""};
};

TEST_F(FromTheFailureHand, TheFirstTestRunsAsFromTheFailureItself) {
  // the hand is where the failure left it: TOUCH-TEST's own primitives only
  const std::vector<std::string> sent = Run("TOUCH-TEST", true);
  ASSERT_EQ(sent.size(), 3u);
  EXPECT_EQ(sent[0], MoveToHeight(0.10 + tuning_.touch_test_lift));
  EXPECT_EQ(sent[2], "SEPARATE 0.1300");  // TOUCH-TEST reopens the fingers fully
}

TEST_F(FromTheFailureHand, ALaterTestPutsTheHandAndFingersBackFirst) {
  // after TOUCH-TEST: 1 cm up, fingers at their widest. CENTRE-BUMP-TEST starts by going up,
  // setting the fingers as they were at the failure, over the failure point and down to it
  Run("TOUCH-TEST", true);
  const std::vector<std::string> sent = Run("CENTRE-BUMP-TEST", true);
  ASSERT_GE(sent.size(), 4u);
  const std::string up = MoveToHeight(0.10 + tuning_.touch_test_lift + tuning_.bump_lift);
  EXPECT_EQ(sent[0], up);
  EXPECT_EQ(sent[1], "SEPARATE 0.1250");
  EXPECT_EQ(sent[2], up);
  EXPECT_EQ(sent[3], "MOVETO z=0.100");
  // the thesis's MOA runs it from where TOUCH-TEST left the hand
  Run("TOUCH-TEST", false);
  const std::vector<std::string> plain = Run("CENTRE-BUMP-TEST", false);
  ASSERT_FALSE(plain.empty());
  EXPECT_NE(plain[1], "SEPARATE 0.1250");
}

}  // namespace
}  // namespace mend::core
