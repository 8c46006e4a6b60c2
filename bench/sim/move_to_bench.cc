// One MOVETO (IK + trajectory + guarded execution + feedback), alternating between two frames
// over the rock so every iteration is a real move of about 10 cm.
#include <benchmark/benchmark.h>

#include "sim/units/mujoco_arm.h"

namespace mend::sim {
namespace {

void BM_MoveTo(benchmark::State& state) {
  World world(MEND_BENCH_DATA_DIR "/mjcf/pickup.xml");
  ErrorSources errors;
  MujocoArm arm(&world, &errors);
  core::HandFrame high, low;
  high.approach = low.approach = {0, 0, -1};
  high.sliding = low.sliding = {0, 1, 0};
  high.position = {0.6, 0.0, 0.25};
  low.position = {0.6, 0.0, 0.15};
  if (arm.MoveTo(high).completion != core::Completion::kCompleted) {
    state.SkipWithError("first MOVETO failed");
    return;
  }
  bool up = false;
  for (auto _ : state) {
    core::ArmFeedback feedback = arm.MoveTo(up ? high : low);
    if (feedback.completion != core::Completion::kCompleted) {
      state.SkipWithError("MOVETO did not complete");
      break;
    }
    up = !up;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MoveTo)->Unit(benchmark::kMillisecond);

void BM_InverseKinematics(benchmark::State& state) {
  World world(MEND_BENCH_DATA_DIR "/mjcf/pickup.xml");
  ArmKinematics kinematics(world.model(), world.index());
  core::HandFrame target;
  target.approach = {0, 0, -1};
  target.sliding = {0, 1, 0};
  target.position = {0.6, 0.1, 0.1};
  ArmJoints home;
  for (int i = 0; i < kArm; ++i) home[i] = world.index().home_pose[i];
  for (auto _ : state) {
    benchmark::DoNotOptimize(kinematics.Inverse(target, home));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_InverseKinematics)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mend::sim
