// Tests for sim/errors/action_servo_injector.cc: an injection lands on its action's own
// MOVETO and is reported fired; one whose action ends first (fails into recovery, completes, or
// another action begins) is disarmed and not reported, and the next MOVETO draws its own error.
#include "sim/errors/action_servo_injector.h"

#include <gtest/gtest.h>

namespace mend::sim {
namespace {

using core::Activity;

core::TraceEvent To(Activity to, int node, const std::string& text = "") {
  core::TraceEvent event;
  event.kind = core::EventKind::kTransition;
  event.to = to;
  event.node = node;
  event.text = text;
  return event;
}

// Servo errors of exactly 0 unless injected, so an injected offset is seen as it is.
ErrorSources NoNoise() {
  ErrorConfig config;
  config.servo_probability = 0;
  return ErrorSources(config, 1);
}

const std::array<double, kArm> kOffset{0.04, 0, 0, 0, 0, 0};

// Begins MOVE-HAND-TO-GRASP at node 3 and runs `moves` of its MOVETOs.
void RunGrasp(ActionServoInjector* injector, ErrorSources* errors, int moves,
              std::vector<std::array<double, kArm>>* drawn) {
  injector->OnEvent(To(Activity::kActionInitiator, 3, "MOVE-HAND-TO-GRASP(ROCK1)"));
  for (int i = 0; i < moves; ++i) {
    injector->OnEvent(To(Activity::kActionInterpreter, 3));
    injector->OnEvent(To(Activity::kExecute, 3));
    drawn->push_back(errors->NextServoError());
  }
}

TEST(ActionServoInjectorTest, TheSecondMotionOfTheActionIsHitAndReported) {
  ErrorSources errors = NoNoise();
  ActionServoInjector injector(&errors, {{"lowering", "MOVE-HAND-TO-GRASP", 1, kOffset}});
  std::vector<std::array<double, kArm>> drawn;
  RunGrasp(&injector, &errors, 2, &drawn);
  injector.OnEvent(To(Activity::kActionCompletor, 3));
  EXPECT_EQ(drawn[0][0], 0);
  EXPECT_EQ(drawn[1], kOffset);
  ASSERT_EQ(injector.fired().size(), 1u);
  EXPECT_EQ(injector.fired()[0].name, "lowering");
  EXPECT_EQ(injector.fired()[0].node, 3);
}

TEST(ActionServoInjectorTest, AnActionThatEndsBeforeTheMotionDisarmsIt) {
  for (const Activity end : {Activity::kRecovery, Activity::kActionCompletor,
                             Activity::kActionInitiator, Activity::kAcquire}) {
    ErrorSources errors = NoNoise();
    ActionServoInjector injector(&errors, {{"lowering", "MOVE-HAND-TO-GRASP", 1, kOffset}});
    std::vector<std::array<double, kArm>> drawn;
    RunGrasp(&injector, &errors, 1, &drawn);  // the first MOVETO fails, say
    injector.OnEvent(To(end, 3, "LIFT(ROCK1)"));
    // the recovery's (or the next action's) MOVETO is not hit
    drawn.push_back(errors.NextServoError());
    injector.Finish();
    EXPECT_EQ(drawn[1][0], 0) << core::ActivityName(end);
    EXPECT_TRUE(injector.fired().empty()) << core::ActivityName(end);
  }
}

TEST(ActionServoInjectorTest, ATrialEndingInsideTheActionKeepsWhatRan) {
  ErrorSources errors = NoNoise();
  ActionServoInjector injector(&errors, {{"first", "MOVE-HAND-TO-GRASP", 0, kOffset},
                                         {"second", "MOVE-HAND-TO-GRASP", 1, kOffset}});
  std::vector<std::array<double, kArm>> drawn;
  RunGrasp(&injector, &errors, 1, &drawn);
  injector.Finish();
  ASSERT_EQ(injector.fired().size(), 1u);
  EXPECT_EQ(injector.fired()[0].name, "first");
}

TEST(ActionServoInjectorTest, OnlyTheFirstExecutionOfTheActionIsHit) {
  ErrorSources errors = NoNoise();
  ActionServoInjector injector(&errors, {{"first", "MOVE-HAND-TO-GRASP", 0, kOffset}});
  std::vector<std::array<double, kArm>> drawn;
  RunGrasp(&injector, &errors, 1, &drawn);
  RunGrasp(&injector, &errors, 1, &drawn);
  injector.Finish();
  EXPECT_EQ(drawn[0], kOffset);
  EXPECT_EQ(drawn[1][0], 0);
  EXPECT_EQ(injector.fired().size(), 1u);
}

}  // namespace
}  // namespace mend::sim
