#include "tools/campaign/records/true_causes.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace mend::campaign {
namespace {

std::string Bare(const std::string& call) {
  return call.substr(0, call.find('('));
}

double Value(const WorldSample& sample, const std::string& key, double fallback = 0) {
  auto it = sample.values.find(key);
  return it == sample.values.end() ? fallback : it->second;
}

double RockMass(const WorldSample& sample) {
  if (sample.values.count("rock.mass")) return sample.values.at("rock.mass");
  return kRockDensity * 8 * Value(sample, "rock.half_x") * Value(sample, "rock.half_y") *
         Value(sample, "rock.half_z");
}

// The failed action of episode `index` and the node it failed at.
struct FailureAt {
  int node = -1;
  std::string action;
};

FailureAt Failure(const PolicyRun& run, size_t index) {
  const recovery::RecoveryEpisode& episode = run.episodes[index];
  return {episode.failed_node, Bare(episode.failed_action)};
}

bool TouchesObstacle(const PolicyRun& run, int node) {
  for (const sim::FailureFacts& facts : run.failure_facts) {
    if (facts.node == node) return facts.touches_obstacle;
  }
  return false;
}

// Rule 1: an injected servo error is a cause of the failure of the node it was injected into,
// and, when that node did not fail, of the first failure after it (an untriggered error seen
// downstream, e.g. GRASP closing on nothing).
void ServoCauses(const PolicyRun& run, size_t index, std::set<std::string>* causes) {
  const FailureAt at = Failure(run, index);
  for (const sim::FiredInjection& fired : run.result.fired_injections) {
    bool failed_there = false;
    int first_after = -1;
    for (const recovery::RecoveryEpisode& e : run.episodes) {
      if (e.failed_node == fired.node) failed_there = true;
      if (e.failed_node > fired.node && first_after < 0) first_after = e.failed_node;
    }
    if (at.node == fired.node || (!failed_there && at.node == first_after)) {
      causes->insert("SERVO-ERROR@" + fired.action);
    }
  }
}

}  // namespace

std::string CauseKey(const recovery::Explanation& explanation) {
  if (explanation.chain.empty()) return "";
  const recovery::ChainLink& leaf = explanation.chain.back();
  return Bare(leaf.reason) + "@" + Bare(leaf.action);
}

double CalibrationDisplacement(const WorldSample& sample) {
  // the EYE triangulates with the nominal calibration: a head displaced by o and turned by a
  // small rotation vector r sees a rock at p (d = p - head) where p - o - r x d is
  const double d[3] = {Value(sample, "rock.x") - kHeadPosition[0],
                       Value(sample, "rock.y") - kHeadPosition[1],
                       Value(sample, "rock.half_z") - kHeadPosition[2]};
  const double r[3] = {Value(sample, "camera.rotation_x"), Value(sample, "camera.rotation_y"),
                       Value(sample, "camera.rotation_z")};
  const double ex = Value(sample, "camera.offset_x") + (r[1] * d[2] - r[2] * d[1]);
  const double ey = Value(sample, "camera.offset_y") + (r[2] * d[0] - r[0] * d[2]);
  return std::hypot(ex, ey);
}

std::vector<std::string> TrueCauses(const WorldSample& sample, const PolicyRun& run, size_t index) {
  std::set<std::string> causes;
  const FailureAt at = Failure(run, index);
  ServoCauses(run, index, &causes);
  const bool grasping = at.action == "APPROACH" || at.action == "MOVE-HAND-TO-GRASP" ||
                        at.action == "GRASP" || at.action.rfind("SEARCH-", 0) == 0 ||
                        at.action == "MOVE-HAND-TO-GRASP-PERPENDICULAR";
  const bool lifting = at.action == "LIFT" || at.action == "TRANSPORT";
  // Rule 2: LOCATE's estimate displaced by the calibration error beyond what the open hand
  // absorbs is LOCATION incorrectly provided by LOCATE (its INACCURACY), for the actions that
  // use the location.
  if (grasping && CalibrationDisplacement(sample) > kGraspMargin)
    causes.insert("INACCURACY@LOCATE");
  // Rule 3: a rock whose narrower footprint is wider than the open hand is not GRASPABLE.
  const double narrow = 2 * std::min(Value(sample, "rock.half_x"), Value(sample, "rock.half_y"));
  if (grasping && narrow > kOpenHand) causes.insert("GRASPABLE@MOVE-HAND-TO-GRASP");
  // Rule 4: a wedged rock, or one heavier than the arm lifts, is not MOVABLE.
  if (lifting && (sample.wedged || RockMass(sample) > kMaxPayload)) {
    causes.insert("MOVABLE@" + at.action);
  }
  // Rule 5: a rock the grip cannot hold against gravity (2 pads x grip force x friction <
  // weight) slides out of the hand.
  const double friction = Value(sample, "rock.friction", 1.5);
  if ((at.action == "GRASP" || lifting) && 2 * kGripForce * friction < RockMass(sample) * 9.81) {
    causes.insert("SLIDE-OUT@GRASP");
  }
  // Rule 6: the labeller (sim/truth/outcome_labeller.h) seeing the rock squeezed out of the
  // closing hand to either side (Fig 5.9) at a GRASP failure is a SLIDE-OUT of GRASP.
  if (const sim::TrueOutcome* truth = sim::FindTrueOutcome(run.true_outcomes, at.node)) {
    if (at.action == "GRASP" && truth->label.outcome.rfind("SLIDE-OUT", 0) == 0) {
      causes.insert("SLIDE-OUT@GRASP");
    }
  }
  // Rule 7: the robot touching the boulder at the failure is a COLLISION of the failed action.
  if (TouchesObstacle(run, at.node)) causes.insert("COLLISION@" + at.action);
  return {causes.begin(), causes.end()};
}

}  // namespace mend::campaign
