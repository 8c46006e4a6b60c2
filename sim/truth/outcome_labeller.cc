#include "sim/truth/outcome_labeller.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/physics/contacts.h"
#include "sim/physics/robot_index.h"
#include "sim/truth/ground_truth.h"

namespace mend::sim {
namespace {

using core::operator-;

constexpr double kDeg = 180 / M_PI;
constexpr int kSliding = 0, kPisv = 1, kApproach = 2;  // the hand axes, in this order

// An interval along one hand axis: m from grasp_site.
struct Span {
  double lo = 0, hi = 0;
  double centre() const { return (lo + hi) / 2; }
};
using HandSpans = std::array<Span, kApproach + 1>;

// The hand frame as an origin and its sliding, PISV and approach axes.
struct HandAxes {
  core::Vec3 origin;
  std::array<core::Vec3, 3> axis;
};

HandAxes Axes(const World& world) {
  const core::HandFrame f = TrueHandFrame(world);
  return {f.position, {f.sliding, core::Cross(f.approach, f.sliding), f.approach}};
}

// Geom `g` in hand coordinates: its span along each hand axis.
HandSpans InHand(const World& world, const HandAxes& hand, int g) {
  const double* p = world.data()->geom_xpos + 3 * g;
  const core::Vec3 offset = core::Vec3{p[0], p[1], p[2]} - hand.origin;
  HandSpans spans;
  for (int i = 0; i < 3; ++i) {
    const double c = core::Dot(offset, hand.axis[i]);
    const double e = TrueGeomShape(world, g).HalfExtent(hand.axis[i]);
    spans[i] = {c - e, c + e};
  }
  return spans;
}

// The angle between body `body`'s up direction now and under `quat` (deg), in the body's
// frame: yaw does not count.
double TiltSince(const World& world, int body, const std::array<double, 4>& quat) {
  double before[9];
  mju_quat2Mat(before, quat.data());
  const double* now = world.data()->xmat + 9 * body;
  // the world's z axis in the body's frame is the third row of its rotation matrix
  double dot = before[6] * now[6] + before[7] * now[7] + before[8] * now[8];
  return std::acos(std::clamp(dot, -1.0, 1.0)) * kDeg;
}

// Everything the labels are decided on.
struct Look {
  int body = -1;
  HandAxes hand;
  HandContacts contacts;
  HandSpans rock, left, right, palm;
  core::Vec3 moved{0, 0, 0};  // the rock's centre since `before`, robot coordinates (m)
  double tilt = 0;            // since `before` (deg)
  bool between = false;       // the rock is between the pads (it fits there)
  std::string text;           // the evidence
};

Look LookAt(const World& world, const RockBefore& before, const std::string& rock_body) {
  const mjModel* m = world.model();
  Look look;
  look.body = RequireBody(m, rock_body, world.path());
  const HandGeoms geoms = RequireHandGeoms(world);
  look.hand = Axes(world);
  look.contacts = RockContacts(world, geoms, look.body);
  look.rock = InHand(world, look.hand, m->body_geomadr[look.body]);
  look.left = InHand(world, look.hand, geoms.pad_left);
  look.right = InHand(world, look.hand, geoms.pad_right);
  look.palm = InHand(world, look.hand, geoms.palm);
  const double* p = world.data()->xpos + 3 * look.body;
  look.moved = core::Vec3{p[0], p[1], p[2]} - before.position;
  look.tilt = TiltSince(world, look.body, before.quat);
  const Span& rs = look.rock[kSliding];
  const Span& rp = look.rock[kPisv];
  const Span& ra = look.rock[kApproach];
  // along sliding: within the inner faces; along PISV: overlapping the pads; along the
  // approach: reaching between the fingertips and the palm face
  const bool fits =
      rs.lo > look.right[kSliding].hi - kFitSlack && rs.hi < look.left[kSliding].lo + kFitSlack;
  const bool beside_pads = rp.lo < look.left[kPisv].hi && rp.hi > look.left[kPisv].lo;
  const double tips = std::max(look.left[kApproach].hi, look.right[kApproach].hi);
  // (at least kReachPast beyond the fingertips: a pad resting on the rock's top edge is a
  // touch, not a grasp)
  const bool reached = ra.lo < tips - kReachPast && ra.hi > look.palm[kApproach].hi;
  look.between = fits && beside_pads && reached;
  // the hand on the ground: its lowest fingertip down to the level the rock rests on
  const int rock_geom = m->body_geomadr[look.body];
  const GeomShape rock_shape = TrueGeomShape(world, rock_geom);
  const double support = rock_shape.centre[2] - rock_shape.HalfExtent({0, 0, 1});
  double lowest_tip = 1e9;
  for (const int pad : {geoms.pad_left, geoms.pad_right}) {
    const GeomShape shape = TrueGeomShape(world, pad);
    lowest_tip = std::min(lowest_tip, shape.centre[2] - shape.HalfExtent({0, 0, 1}));
  }
  const RobotIndex& index = world.index();
  const double separation =
      world.data()->qpos[index.qpos[kFingerLeft]] + world.data()->qpos[index.qpos[kFingerRight]];
  char text[400];
  std::snprintf(text, sizeof text,
                "; rock centre in hand coordinates (sliding, PISV, approach) (%.1f, %.1f, %.1f) "
                "mm, half-extent (%.1f, %.1f, %.1f) mm; pad inner faces at %.1f / %.1f mm "
                "(separation %.1f mm); rock moved %.1f mm, tilted %.0f deg; lowest fingertip "
                "%.1f mm above the rock's support",
                rs.centre() * 1000, rp.centre() * 1000, ra.centre() * 1000, (rs.hi - rs.lo) * 500,
                (rp.hi - rp.lo) * 500, (ra.hi - ra.lo) * 500, look.left[kSliding].lo * 1000,
                look.right[kSliding].hi * 1000, separation * 1000, core::Norm(look.moved) * 1000,
                look.tilt, (lowest_tip - support) * 1000);
  look.text = DescribeContacts(look.contacts) + text;
  return look;
}

// A pad resting on the rock: in contact, or its fingertip face within kRestingGap of the rock's
// top and over it along both other axes (a guarded stop leaves a resting pad without contact
// at that instant).
bool OnRock(bool contact, const HandSpans& pad, const HandSpans& rock) {
  if (contact) return true;
  const bool over = pad[kSliding].lo < rock[kSliding].hi && pad[kSliding].hi > rock[kSliding].lo &&
                    pad[kPisv].lo < rock[kPisv].hi && pad[kPisv].hi > rock[kPisv].lo;
  return over && std::abs(pad[kApproach].hi - rock[kApproach].lo) <= kRestingGap;
}

OutcomeLabel Label(const std::string& outcome, const Look& look, const std::string& why = "") {
  OutcomeLabel label;
  label.outcome = outcome;
  label.description = why.empty() ? look.text : why + "; " + look.text;
  return label;
}

// LabelMoveHandToGrasp's label with the signature of the state.
OutcomeLabel WithSignature(OutcomeLabel label, const Look& look) {
  const bool left = OnRock(look.contacts.left, look.left, look.rock);
  const bool right = OnRock(look.contacts.right, look.right, look.rock);
  label.pads = left && right ? "both" : left ? "left" : right ? "right" : "none";
  const Span& rs = look.rock[kSliding];
  label.reach_past_pads =
      std::min(rs.hi - look.left[kSliding].centre(), look.right[kSliding].centre() - rs.lo);
  return label;
}

std::string Format(const char* format, double value) {
  char text[120];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

RockBefore CaptureRock(const World& world, const std::string& rock_body) {
  const int body = RequireBody(world.model(), rock_body, world.path());
  const mjData* d = world.data();
  RockBefore rock;
  rock.position = {d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]};
  for (int i = 0; i < 4; ++i) rock.quat[i] = d->xquat[4 * body + i];
  rock.tilt = std::acos(std::clamp(d->xmat[9 * body + 8], -1.0, 1.0)) * kDeg;
  return rock;
}

namespace {

OutcomeLabel LabelHandToGraspLook(const Look& look) {
  const HandContacts& c = look.contacts;
  if (look.tilt > kKnockedOverDeg) {
    return Label("uncatalogued", look, Format("rock knocked over: tilted %.0f deg", look.tilt));
  }
  const double pushed = std::hypot(look.moved[0], look.moved[1]);
  if (pushed > kPushedAway) {
    return Label("uncatalogued", look,
                 Format("rock pushed away %.0f mm during the move", pushed * 1000));
  }
  if (!c.other.empty()) return Label("uncatalogued", look, "the arm on the rock: " + c.other);
  // 5.2.1 classifies "the possible states of the world": the object within grasp is IN-GRASP
  // whether or not the hand is on the ground ("the hand bumps into the ground because of
  // overshoot" says why it is erroneous, not what the state is; a servo error that stops the
  // hand beside the planned frame, still around the rock, is the same state, with the same
  // recovery). Requiring the ground moved 26 of 187 labels on the standard campaign's seed 1.
  if (look.between) return Label(c.palm ? "PALM-TOUCH" : "IN-GRASP", look);
  // the palm on a rock beside the pads (across the sliding vector the palm is twice as wide):
  // found by outcome discovery; not within grasp, so the thesis's catch-all OUTSIDE-GRASP
  if (c.palm) return Label("OUTSIDE-GRASP", look, "the palm on the rock beside the pads");
  const bool left = OnRock(c.left, look.left, look.rock);
  const bool right = OnRock(c.right, look.right, look.rock);
  // 5.2.1: "DOUBLE-TOUCH occurs when both fingers contact an object which is wider than the
  // maximum finger separation" (the hand is open: its pads' inner faces are that far apart)
  const Span& rs = look.rock[kSliding];
  const double open = look.left[kSliding].lo - look.right[kSliding].hi;
  const bool wider = rs.hi - rs.lo > open;
  if (left && right && !wider) {
    return Label("uncatalogued", look, "both fingers on a rock narrower than the open hand");
  }
  if (left && right) return Label("DOUBLE-TOUCH", look);
  // a rock under both fingers that only one rests on: the hand tilted onto that one — still
  // both fingers on a rock too wide for the hand
  const bool under_both = (left || right) && rs.lo < look.right[kSliding].centre() &&
                          rs.hi > look.left[kSliding].centre();
  if (under_both && wider) return Label("DOUBLE-TOUCH", look);
  // one finger on a rock under the hand's centre and longer than the open hand along the
  // sliding vector: the thesis's Fig 5.8, which looks like LEFT- or RIGHT-TOUCH but cannot be
  // grasped in this orientation (5.2.5: "the object is too large and hence not graspable")
  if ((left || right) && rs.lo < 0 && rs.hi > 0 && rs.hi - rs.lo > open) {
    return Label("uncatalogued", look,
                 "one finger on a rock longer than the open hand; thesis Fig 5.8");
  }
  if (left) return Label("LEFT-TOUCH", look);
  if (right) return Label("RIGHT-TOUCH", look);
  return Label("OUTSIDE-GRASP", look);
}

}  // namespace

OutcomeLabel LabelMoveHandToGrasp(const World& world, const RockBefore& before,
                                  const std::string& rock_body) {
  const Look look = LookAt(world, before, rock_body);
  return WithSignature(LabelHandToGraspLook(look), look);
}

OutcomeLabel LabelGraspSlideOut(const World& world, const RockBefore& before_grasp,
                                const std::string& rock_body) {
  const Look look = LookAt(world, before_grasp, rock_body);
  if (look.tilt > kKnockedOverDeg) {
    return Label("uncatalogued", look, Format("rock knocked over: tilted %.0f deg", look.tilt));
  }
  if (look.between) return Label("uncatalogued", look, "the rock is still between the pads");
  if (!look.contacts.other.empty() || look.contacts.palm) {
    return Label("uncatalogued", look, "the hand is on the rock");
  }
  const Span& rp = look.rock[kPisv];
  const Span& pads = look.left[kPisv];
  const double side = rp.centre() > pads.centre() ? 1 : -1;
  // beside: the rock's centre beyond the pads' edge on that side, level with the pads
  const Span& rs = look.rock[kSliding];
  const bool level = rs.lo < look.left[kSliding].hi && rs.hi > look.right[kSliding].lo;
  if (!level || (side > 0 ? rp.centre() < pads.hi : rp.centre() > pads.lo)) {
    return Label("uncatalogued", look, "the rock is not beside the pads");
  }
  // squeezed out: moved to that side (a pad may also have pushed it along the sliding vector
  // first, when the hand was off-centre that way too)
  const double out = side * core::Dot(look.moved, look.hand.axis[kPisv]);
  if (out < kSlideOutMinMove) {
    return Label("uncatalogued", look,
                 Format("the rock did not slide out: it moved %.1f mm to the side", out * 1000));
  }
  // ... from where the pads closed on it (the hand does not move during GRASP)
  const double was = rp.centre() - core::Dot(look.moved, look.hand.axis[kPisv]);
  const double half = (rp.hi - rp.lo) / 2;
  if (was - half > pads.hi || was + half < pads.lo) {
    return Label("uncatalogued", look, "the rock was not at the pads as the GRASP began");
  }
  return Label(side > 0 ? "SLIDE-OUT-POSITIVE" : "SLIDE-OUT-NEGATIVE", look);
}

}  // namespace mend::sim
