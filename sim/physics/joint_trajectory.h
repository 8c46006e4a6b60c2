// A smooth joint-space trajectory: minimum-jerk interpolation between two configurations.
#ifndef MEND_SIM_PHYSICS_JOINT_TRAJECTORY_H_
#define MEND_SIM_PHYSICS_JOINT_TRAJECTORY_H_

#include <vector>

namespace mend::sim {

class JointTrajectory {
 public:
  // From `start` to `end`; the duration is set so no joint exceeds its `max_speed` entry,
  // and is at least `min_duration` seconds. All vectors have the same size.
  JointTrajectory(std::vector<double> start, std::vector<double> end,
                  const std::vector<double>& max_speed, double min_duration);

  double duration() const { return duration_; }

  // Position and velocity at time `t` (clamped to [0, duration]).
  void Sample(double t, std::vector<double>* position, std::vector<double>* velocity) const;

 private:
  std::vector<double> start_, end_;
  double duration_;
};

}  // namespace mend::sim

#endif  // MEND_SIM_PHYSICS_JOINT_TRAJECTORY_H_
