#include "sim/truth/failure_witness.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/truth/rock_visibility.h"

namespace mend::sim {
namespace {

bool StartsWith(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

// The estimate in an EYE completion, "[EYE COMPLETED] ROCK1 location (x, y, z) width W height H
// support S ..." (core/actions/primitive.cc, Describe), as a descriptor; none if it does not
// read.
std::optional<core::ObjectDescriptor> ReadEstimate(const std::string& text) {
  core::ObjectDescriptor estimate;
  const size_t at = text.find(" location (");
  if (at == std::string::npos) return std::nullopt;
  core::Vec3& p = estimate.location;
  if (std::sscanf(text.c_str() + at, " location (%lf, %lf, %lf) width %lf height %lf support %lf",
                  &p[0], &p[1], &p[2], &estimate.width, &estimate.height,
                  &estimate.support_level) != 6) {
    return std::nullopt;
  }
  estimate.located = true;
  return estimate;
}

}  // namespace

void FailureWitness::Start(const World* world, const std::string& rock_body,
                           const std::string& object, const CameraCalibrationError* camera_error) {
  world_ = world;
  camera_error_ = camera_error;
  object_ = object;
  const mjModel* m = world->model();
  rock_ = mj_name2id(m, mjOBJ_BODY, rock_body.c_str());
  rock_geom_ = rock_ >= 0 && m->body_geomnum[rock_] > 0 ? m->body_geomadr[rock_] : -1;
  obstacle_ = mj_name2id(m, mjOBJ_BODY, "obstacle1");
  hand_ = {mj_name2id(m, mjOBJ_GEOM, "pad_left"), mj_name2id(m, mjOBJ_GEOM, "pad_right"),
           mj_name2id(m, mjOBJ_GEOM, "palm")};
  intervals_.clear();
  touching_ = TouchesObstacleNow();
  contact_node_ = -1;
  sent_moveto_ = false;
  sent_grasp_ = false;
  grasp_pad_forces_.reset();
  sent_look_relative_ = false;
  sent_look_ = false;
  last_look_.reset();
  last_look_estimate_.reset();
}

bool FailureWitness::TouchesObstacleNow() const {
  if (world_ == nullptr || obstacle_ < 0) return false;
  const mjModel* m = world_->model();
  const mjData* d = world_->data();
  for (int i = 0; i < d->ncon; ++i) {
    const int a = m->geom_bodyid[d->contact[i].geom1];
    const int b = m->geom_bodyid[d->contact[i].geom2];
    const int other = a == obstacle_ ? b : b == obstacle_ ? a : -1;
    if (other > 0 && other != rock_) return true;
  }
  return false;
}

bool FailureWitness::RockInHand() const {
  if (rock_ < 0 || hand_.pad_left < 0 || hand_.pad_right < 0 || hand_.palm < 0) return false;
  const HandContacts c = RockContacts(*world_, hand_, rock_);
  return c.left || c.right || c.palm;
}

core::Vec3 FailureWitness::RockCentre() const {
  if (rock_ < 0) return {0, 0, 0};
  return TrueBodyPosition(*world_, rock_);
}

void FailureWitness::OnEvent(const core::TraceEvent& event) {
  if (world_ == nullptr) return;
  if (event.kind == core::EventKind::kPrimitiveSent) {
    sent_moveto_ = StartsWith(event.text, "(ARM MOVETO");
    sent_grasp_ = StartsWith(event.text, "(ARM GRASP");
    sent_look_ = StartsWith(event.text, "(EYE LOCATE");
    if (StartsWith(event.text, "(EYE ")) {
      sent_look_relative_ = StartsWith(event.text, "(EYE LOCATE-RELATIVE-TO-HAND");
    }
    if (intervals_.empty() || intervals_.back().node != event.node) {
      Interval next;
      next.node = event.node;
      next.rock_start = RockCentre();
      if (rock_geom_ >= 0) next.rock_shape = TrueGeomShape(*world_, rock_geom_);
      const bool touching = TouchesObstacleNow();
      if (!touching) contact_node_ = -1;
      touching_ = touching;
      next.contact_carried_from = touching ? contact_node_ : -1;
      intervals_.push_back(next);
    }
    return;
  }
  if (event.kind != core::EventKind::kCompletionReceived || intervals_.empty()) return;
  // every interval before the current one is "later" than what the current one did
  const size_t current = intervals_.size() - 1;
  if (StartsWith(event.text, "[EYE COMPLETED] " + object_ + " ") && rock_geom_ >= 0) {
    last_look_ = TrueGeomShape(*world_, rock_geom_);
    last_look_estimate_ = ReadEstimate(event.text);
    if (last_look_estimate_) {
      last_look_estimate_->name = object_;
      last_look_estimate_->located_by = sent_look_relative_ ? "LOCATE-RELATIVE-TO-HAND" : "LOCATE";
    }
    for (size_t i = 0; i < current; ++i) intervals_[i].rock_seen_after = true;
  }
  if (sent_grasp_ && StartsWith(event.text, "[ARM COMPLETED]") && rock_ >= 0) {
    grasp_pad_forces_ =
        std::array<double, 2>{PadForceOnRock(hand_.pad_left), PadForceOnRock(hand_.pad_right)};
  }
  if (sent_moveto_ && StartsWith(event.text, "[ARM COMPLETED]") && !RockInHand()) {
    for (size_t i = 0; i < current; ++i) intervals_[i].hand_replaced = true;
  }
}

std::array<double, 2> FailureWitness::RockHidden() const {
  const mjData* d = world_->data();
  const int cameras[2] = {world_->index().eye_left, world_->index().eye_right};
  std::array<core::Vec3, 2> at;
  if (camera_error_ != nullptr && !camera_error_->none()) {
    const std::array<render::CameraPose, 2> poses =
        camera_error_->TruePoses(d, cameras[0], cameras[1]);
    at = {poses[0].position, poses[1].position};
  } else {
    for (int i = 0; i < 2; ++i) {
      at[i] = {d->cam_xpos[3 * cameras[i]], d->cam_xpos[3 * cameras[i] + 1],
               d->cam_xpos[3 * cameras[i] + 2]};
    }
  }
  const GeomShape rock = TrueGeomShape(*world_, rock_geom_);
  return {HiddenByRobot(*world_, rock, rock_geom_, at[0], cameras[0]),
          HiddenByRobot(*world_, rock, rock_geom_, at[1], cameras[1])};
}

double FailureWitness::PadForceOnRock(int pad) const {
  if (pad < 0) return 0;
  const mjModel* m = world_->model();
  const mjData* d = world_->data();
  double force = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool pad_rock = (c.geom1 == pad && m->geom_bodyid[c.geom2] == rock_) ||
                          (c.geom2 == pad && m->geom_bodyid[c.geom1] == rock_);
    if (!pad_rock) continue;
    mjtNum wrench[6];
    mj_contactForce(m, d, i, wrench);
    force += wrench[0];
  }
  return force;
}

void FailureWitness::OnStep() {
  if (world_ == nullptr || intervals_.empty()) return;
  Interval& now = intervals_.back();
  const bool touching = TouchesObstacleNow();
  if (touching && !touching_) {
    now.contact_began = true;
    contact_node_ = now.node;
  }
  if (!touching) contact_node_ = -1;
  touching_ = touching;
  if (rock_ >= 0) {
    const core::Vec3 p = RockCentre();
    now.rock_moved =
        std::max(now.rock_moved, std::hypot(p[0] - now.rock_start[0], p[1] - now.rock_start[1]));
  }
}

WitnessedFailure FailureWitness::AtFailure(int node) const {
  WitnessedFailure failure;
  failure.rock_at_last_look = last_look_;
  failure.last_look_estimate = last_look_estimate_;
  failure.grasp_pad_forces = grasp_pad_forces_;
  if (sent_look_ && rock_geom_ >= 0 && !intervals_.empty() && intervals_.back().node == node) {
    failure.rock_hidden = RockHidden();
  }
  if (!intervals_.empty() && intervals_.back().node == node) {
    failure.obstacle_contact_began = intervals_.back().contact_began;
    failure.rock_at_start = intervals_.back().rock_shape;
  }
  if (!failure.obstacle_contact_began && contact_node_ != node && TouchesObstacleNow()) {
    failure.obstacle_contact_from = contact_node_;
  } else if (!failure.obstacle_contact_began && !intervals_.empty() &&
             intervals_.back().node == node) {
    failure.obstacle_contact_from = intervals_.back().contact_carried_from;
  }
  for (const Interval& interval : intervals_) {
    if (interval.node == node || interval.node < 0) continue;
    const bool pushed = interval.rock_moved > kPushedRock && !interval.rock_seen_after;
    if (!interval.hand_replaced || pushed) {
      if (std::find(failure.effects_persist_from.begin(), failure.effects_persist_from.end(),
                    interval.node) == failure.effects_persist_from.end()) {
        failure.effects_persist_from.push_back(interval.node);
      }
    }
  }
  return failure;
}

}  // namespace mend::sim
