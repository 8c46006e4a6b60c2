// One loaded scene: the model, its simulation state and the servos that drive it.
#ifndef MEND_SIM_PHYSICS_WORLD_H_
#define MEND_SIM_PHYSICS_WORLD_H_

#include <array>
#include <functional>
#include <memory>
#include <string>

#include "sim/physics/data_pool.h"
#include "sim/physics/model_loader.h"
#include "sim/physics/robot_index.h"
#include "sim/physics/servo.h"

struct mjData_;
typedef struct mjData_ mjData;

namespace mend::sim {

// Owns mjModel and mjData. The model is read-only after loading; everything that changes
// lives in mjData and the servo set points. Not thread-safe: one World per worker. Its mjData
// comes from the thread's pool (sim/physics/data_pool.h) and goes back to it.
class World {
 public:
  // Loads `scene_path`, resolves the documented names and puts the robot home, letting the
  // scene settle for `settle_s` (ResetToHome). Throws ModelError. A caller that changes the
  // model and resets again before any step passes 0: the state is the same, without the steps.
  explicit World(const std::string& scene_path, double settle_s = kHomeSettleSeconds);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const mjModel* model() const { return model_.get(); }
  // For set-ups that change the world itself (a camera's true pose, a rock's friction);
  // never for MEND's belief.
  mjModel* mutable_model() { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  const RobotIndex& index() const { return index_; }
  const std::string& path() const { return path_; }
  ServoSetPoints& set_points() { return set_points_; }

  // The potentiometer offsets of the servos (reading minus true joint position; the arm's
  // error sources). The set points are moved so that the robot holds its present pose.
  void SetPotOffsets(const std::array<double, kServoCount>& offsets);

  // Puts the robot in its home pose (custom numeric home_pose), everything else in the
  // model's initial state, and lets the scene settle for `settle_s` seconds. The
  // potentiometer offsets stay.
  void ResetToHome(double settle_s = kHomeSettleSeconds);

  // How long ResetToHome lets the scene settle by default (s).
  static constexpr double kHomeSettleSeconds = 0.3;

  // One physics step with the servos applied. False once the simulation has become invalid
  // (MuJoCo reset it after a bad acceleration, or a MuJoCo error): see fault().
  bool Step();

  // Recomputes the derived quantities (positions, contacts, sensors) for the current state
  // without advancing time, so sensor readings match qpos exactly.
  void Forward();

  // Steps for `seconds` with the current set points; false on a fault.
  bool StepFor(double seconds);

  // Calls `hook` after every step from now on (an empty function removes it).
  void set_step_hook(std::function<void()> hook) { step_hook_ = std::move(hook); }

  // Empty while the simulation is valid; otherwise what went wrong.
  const std::string& fault() const { return fault_; }

  // Ends the simulation for good (a trial's limit on simulated or wall time ran out): every
  // later Step fails and fault() is `reason`, resets included. The first reason stays.
  void Stop(const std::string& reason);
  bool stopped() const { return !stop_.empty(); }

 private:
  std::string path_;
  ModelPtr model_;
  PooledData data_;
  RobotIndex index_;
  ServoSetPoints set_points_;
  std::string fault_;
  std::string stop_;
  std::function<void()> step_hook_;
};

}  // namespace mend::sim

#endif  // MEND_SIM_PHYSICS_WORLD_H_
