// Scoring a trial against ground truth, after the fact (design.md section 1: truth is for
// driving physics and for scoring only; MEND never sees this).
#ifndef MEND_SIM_TRUTH_TASK_SCORE_H_
#define MEND_SIM_TRUTH_TASK_SCORE_H_

#include <string>
#include <vector>

#include "core/operative/vec3.h"
#include "sim/physics/world.h"

namespace mend::sim {

struct TaskScore {
  bool scored = false;                  // false when the plan has no known goal to check
  bool success = false;                 // the goal really holds in the simulator
  std::string goal;                     // e.g. "ROCK1 lifted" / "ROCK1 on STATION1"
  std::string verdict;                  // what the truth shows, in words with numbers
  core::Vec3 object_position{0, 0, 0};  // the object's true final position
  // The numbers behind the verdict (a falsifier's margin): PICKUP's rise (m) above the start and
  // whether both fingers touch the object; COLLECT's horizontal distance (m) from the station
  // centre, the station's tolerance (m), whether the object rests on it and is released.
  double rise = 0;
  bool held = false;
  double station_offset = 0, station_tolerance = 0;
  bool resting = false, released = false;
};

// The true start of an object, recorded before the plan runs (the lift is measured from it).
struct ObjectStart {
  std::string body;  // MJCF body name, e.g. "rock1"
  core::Vec3 position{0, 0, 0};
};

// The MJCF body name of a plan constant: ROCK1 -> rock1.
std::string BodyName(const std::string& constant);

// Checks the goal of `plan` with `args` in the world's true state: PICKUP(rock) holds when
// the rock is at least `kLiftedHeight` above its start and touches both fingers; COLLECT(rock,
// station) when it rests on the station within the station's tolerance. Other plans are left
// unscored.
TaskScore ScoreTask(const World& world, const std::string& plan,
                    const std::vector<std::string>& args, const ObjectStart& start);

inline constexpr double kLiftedHeight = 0.05;  // m

}  // namespace mend::sim

#endif  // MEND_SIM_TRUTH_TASK_SCORE_H_
