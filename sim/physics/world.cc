#include "sim/physics/world.h"

#include <mujoco/mujoco.h>

#include <cmath>

#include "sim/physics/mujoco_errors.h"

namespace mend::sim {

World::World(const std::string& scene_path, double settle_s)
    : path_(scene_path), model_(LoadModel(scene_path)) {
  index_ = ResolveRobotIndex(model_.get(), path_);
  data_ = TakePooledData(model_.get());  // ResetToHome resets it
  ResetToHome(settle_s);
}

World::~World() = default;

void World::ResetToHome(double settle_s) {
  mj_resetData(model_.get(), data());
  fault_ = stop_;
  const std::array<double, kServoCount> offsets = set_points_.pot_offset;
  set_points_ = ServoSetPoints{};
  set_points_.pot_offset = offsets;
  for (int i = 0; i < kServoCount; ++i) {
    double q = i < kServoCount - 2 ? index_.home_pose[i] : 0.0;
    data_->qpos[index_.qpos[i]] = q;
    set_points_.position[i] = q + offsets[i];
  }
  mj_forward(model_.get(), data());
  StepFor(settle_s);
}

void World::SetPotOffsets(const std::array<double, kServoCount>& offsets) {
  for (int i = 0; i < kServoCount; ++i) {
    set_points_.position[i] += offsets[i] - set_points_.pot_offset[i];
  }
  set_points_.pot_offset = offsets;
}

void World::Stop(const std::string& reason) {
  if (stop_.empty()) stop_ = reason.empty() ? std::string("stopped") : reason;
  fault_ = stop_;
}

bool World::Step() {
  if (!fault_.empty()) return false;
  const int bad_before = data_->warning[mjWARN_BADQACC].number +
                         data_->warning[mjWARN_BADQPOS].number +
                         data_->warning[mjWARN_BADQVEL].number;
  try {
    ApplyServo(model_.get(), index_, set_points_, data());
    mj_step(model_.get(), data());
  } catch (const MujocoError& e) {
    fault_ = e.what();
    return false;
  }
  const int bad_after = data_->warning[mjWARN_BADQACC].number +
                        data_->warning[mjWARN_BADQPOS].number +
                        data_->warning[mjWARN_BADQVEL].number;
  if (bad_after != bad_before) {
    // MuJoCo has reset the state (data_->time is 0 now); its warning says where and when
    std::string said;
    for (const std::string& warning : TakeMujocoWarnings()) {
      said += (said.empty() ? "" : "; ") + warning;
    }
    fault_ =
        "simulation became unstable (MuJoCo reset the state after a bad position, velocity "
        "or acceleration)" +
        (said.empty() ? std::string() : ": MuJoCo: " + said);
    return false;
  }
  if (step_hook_) step_hook_();
  return true;
}

void World::Forward() {
  mj_forward(model_.get(), data());
}

bool World::StepFor(double seconds) {
  const int steps = static_cast<int>(std::lround(seconds / model_->opt.timestep));
  for (int i = 0; i < steps; ++i) {
    if (!Step()) return false;
  }
  return true;
}

}  // namespace mend::sim
