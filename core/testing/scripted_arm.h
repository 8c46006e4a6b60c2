// A scripted ARM: a hand that moves exactly (unless told otherwise), fingers that stop on an
// object between them, touch sensors that fire when they do, and failures on demand. Enough
// physics-free believability to exercise MEND's executive and recovery.
#ifndef MEND_CORE_TESTING_SCRIPTED_ARM_H_
#define MEND_CORE_TESTING_SCRIPTED_ARM_H_

#include <optional>
#include <string>

#include "core/operative/arm_unit.h"
#include "core/testing/scripted_world.h"

namespace mend::core::testing {

class ScriptedArm : public ArmUnit {
 public:
  // A hand at `start` with the fingers `separation` apart, in `world` (not owned).
  ScriptedArm(ScriptedWorld* world, const HandFrame& start, double separation,
              double max_separation = 0.08);

  // The ArmUnit primitives (see core/operative/arm_unit.h), carried out on the scripted world.
  ArmFeedback MoveTo(const HandFrame& target) override;
  ArmFeedback Separate(double width) override;
  ArmFeedback CloseUntilTouch() override;
  ArmFeedback Grasp() override;
  ArmFeedback Sense() override;
  double MaxSeparation() const override { return max_separation_; }

  //--------------------------------------------------------------------------------------------
  // Error sources

  // The next MoveTo ends `offset` from its target and answers `completion` (e.g.
  // TOLERANCE-EXCEEDED with a servo error, SATURATION).
  void FailNextMove(Completion completion, const Vec3& offset = {0, 0, 0});
  // The next Grasp lets the object slide out (thesis 5.3): the fingers close on nothing.
  void SlipNextGrasp() { slip_next_grasp_ = true; }
  // The next MoveTo that carries an object lets it slip out on the way (too heavy or too
  // slippery): the object falls to its support, the fingers close on nothing, touch goes quiet.
  void DropOnNextCarry() { drop_on_next_carry_ = true; }
  // The next Grasp holds the object by one pad and an edge: the other pad reads only
  // `weaker_touch` (N) instead of the squeeze's 5 N.
  void GraspByAnEdgeNext(double weaker_touch) { edge_touch_ = weaker_touch; }

  // Counts, for tests and benchmarks.
  int moves() const { return moves_; }
  const HandFrame& true_hand() const { return hand_; }
  double separation() const { return separation_; }

 private:
  ScriptedObject* ObjectBetweenFingers();
  ScriptedObject* HeldObject();
  void CloseOn(double touch_force, bool hold);
  void Release();
  bool Bumps(const HandFrame& target, double* stop_z, double* left, double* right);
  ArmFeedback Feedback(Completion completion, std::string detail = "") const;

  ScriptedWorld* world_;
  HandFrame hand_;
  HandFrame planned_;
  double separation_;
  double max_separation_;
  double left_touch_ = 0;
  double right_touch_ = 0;
  Vec3 held_offset_{0, 0, 0};  // object centre minus hand position while held
  std::optional<std::pair<Completion, Vec3>> next_move_fault_;
  bool slip_next_grasp_ = false;
  bool drop_on_next_carry_ = false;
  double edge_touch_ = -1;  // < 0: none
  int moves_ = 0;
};

}  // namespace mend::core::testing

#endif  // MEND_CORE_TESTING_SCRIPTED_ARM_H_
