// What physics did while each trace node ran, for the true causes of a campaign's failures
// (scoring only: MEND never sees it). Watches the executive's events and every physics step:
// which node's primitives are running, when the robot begins to touch the boulder, how far the
// rock moves, the rock as each look at it saw it, and when the hand is moved with nothing in
// it. The rules that read these facts are in tools/campaign/trial/true_causes.cc.
#ifndef MEND_SIM_TRUTH_FAILURE_WITNESS_H_
#define MEND_SIM_TRUTH_FAILURE_WITNESS_H_

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/exec/trace_event.h"
#include "core/world/descriptors.h"
#include "sim/errors/camera_calibration_error.h"
#include "sim/physics/contacts.h"
#include "sim/physics/world.h"
#include "sim/truth/ground_truth.h"

namespace mend::sim {

// A rock moved more than this horizontally during a node was pushed (m): the LOCATE error the
// open hand absorbs (tools/campaign/trial/true_causes.h, kGraspMargin).
inline constexpr double kPushedRock = 0.015;

// The witness's account of the failure of one node, taken when it reaches recovery.
struct WitnessedFailure {
  // A contact between the robot and the boulder began during the node's motion (from its
  // first primitive to the failure); one that was already there at its start does not count.
  bool obstacle_contact_began = false;
  // Otherwise, when a contact that began in an earlier node and lasted into the failed node's
  // motion (there when its first primitive was sent), or to the failure, touches the boulder:
  // that node (e.g. a MOVE-HAND-TO-GRASP that ran into the boulder, before an APPROACH that
  // could not get away from it, or only just did); -1 if none.
  int obstacle_contact_from = -1;
  // The rock as the last completed look at it (LOCATE or LOCATE-RELATIVE-TO-HAND) saw it, and
  // what that look estimated (location, width, height, support level; located_by the look).
  std::optional<GeomShape> rock_at_last_look;
  std::optional<core::ObjectDescriptor> last_look_estimate;
  // The rock when the failed node's first primitive was sent (none for a node that failed
  // before it sent one).
  std::optional<GeomShape> rock_at_start;
  // The normal force each pad (left, right) pressed on the rock with when the last GRASP
  // completed (N, from the contacts); none before a GRASP.
  std::optional<std::array<double, 2>> grasp_pad_forces;
  // The earlier nodes whose effects on the world persist to this failure: since each ended,
  // no MOVETO has completed with the rock out of the hand, or it pushed the rock and no look
  // at the rock has completed since. In execution order.
  std::vector<int> effects_persist_from;
  // When the failed node's last primitive was a look (LOCATE, LOCATE-RELATIVE-TO-HAND): the
  // fraction of the rock the robot's own body hid from the left and the right camera, at their
  // true poses, as the look was taken (sim/truth/rock_visibility.h).
  std::optional<std::array<double, 2>> rock_hidden;
};

class FailureWitness {
 public:
  // Watches `world` (not owned); `rock_body` is the rock the trial's task concerns and `object`
  // MEND's name for it (e.g. "rock1", "ROCK1"). A model without the rock or the boulder
  // leaves those facts empty.
  // `camera_error` (not owned; may be null: none) gives the cameras' true poses.
  void Start(const World* world, const std::string& rock_body, const std::string& object,
             const CameraCalibrationError* camera_error = nullptr);

  void OnEvent(const core::TraceEvent& event);
  void OnStep();

  // What happened up to now at node `node`, which has just failed.
  WitnessedFailure AtFailure(int node) const;

  // Whether a robot part other than the rock touches the boulder now.
  bool TouchesObstacleNow() const;

 private:
  // One run of a node's primitives, uninterrupted by another node's.
  struct Interval {
    int node = -1;
    core::Vec3 rock_start{0, 0, 0};
    std::optional<GeomShape> rock_shape;  // the rock's shape and pose at the start
    double rock_moved = 0;                // largest horizontal distance from rock_start (m)
    bool hand_replaced = false;           // a later MOVETO completed with the rock out of the hand
    bool rock_seen_after = false;         // a later look at the rock completed
    bool contact_began = false;           // a robot-boulder contact began in it
    int contact_carried_from = -1;        // the node of a contact there at its start
  };

  bool RockInHand() const;
  core::Vec3 RockCentre() const;
  // The fraction of the rock the robot hides from each camera now (RockHidden in
  // WitnessedFailure).
  std::array<double, 2> RockHidden() const;
  // The normal force of the contacts between geom `pad` and the rock now (N).
  double PadForceOnRock(int pad) const;

  const World* world_ = nullptr;
  const CameraCalibrationError* camera_error_ = nullptr;
  std::string object_;
  int rock_ = -1, rock_geom_ = -1, obstacle_ = -1;
  HandGeoms hand_;
  std::vector<Interval> intervals_;
  bool touching_ = false;     // the robot touched the boulder at the last look at contacts
  int contact_node_ = -1;     // the node in which the present contact began, if any
  bool sent_moveto_ = false;  // the last primitive sent was an ARM MOVETO
  bool sent_grasp_ = false;   // the last primitive sent was an ARM GRASP
  std::optional<std::array<double, 2>> grasp_pad_forces_;
  bool sent_look_relative_ = false;  // the last EYE primitive sent was LOCATE-RELATIVE-TO-HAND
  bool sent_look_ = false;           // the last primitive sent was an EYE look
  std::optional<GeomShape> last_look_;
  std::optional<core::ObjectDescriptor> last_look_estimate_;
};

}  // namespace mend::sim

#endif  // MEND_SIM_TRUTH_FAILURE_WITNESS_H_
