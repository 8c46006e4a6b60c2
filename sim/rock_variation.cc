#include "sim/rock_variation.h"

#include <mujoco/mujoco.h>

namespace mend::sim {
namespace {

constexpr double kAnchoredDamping = 1e5;  // N s/m, N m s/rad
constexpr double kAnchoredFriction = 8;
constexpr int kRockPriority = 10;  // above every geom of the scenes (default 0)

// The rock's own friction governs its contacts: MuJoCo otherwise takes the larger of the two
// geoms' coefficients, so the pads' 1.5 would hide a slippery rock.
void SetFriction(mjModel* m, int body, double friction) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body) continue;
    m->geom_friction[3 * g] = friction;
    m->geom_priority[g] = kRockPriority;
  }
}

}  // namespace

void ApplyRockVariation(World* world, int body, const RockVariation& variation) {
  mjModel* m = world->mutable_model();
  if (variation.mass) {
    const double scale = *variation.mass / m->body_mass[body];
    m->body_mass[body] = *variation.mass;
    for (int i = 0; i < 3; ++i) m->body_inertia[3 * body + i] *= scale;
  }
  if (variation.friction) SetFriction(m, body, *variation.friction);
  if (variation.anchored) {
    // the free joint's six dofs so heavily damped that the arm's forces move the rock by
    // fractions of a millimetre per second: effectively fixed, with contacts unchanged
    const int dof = m->body_dofadr[body];
    for (int i = 0; i < m->body_dofnum[body]; ++i) m->dof_damping[dof + i] = kAnchoredDamping;
    SetFriction(m, body, kAnchoredFriction);
  }
  // the contact solver's regularisation depends on the masses: recompute it (this puts the
  // state back to qpos0, so the robot goes home again)
  if (variation.mass) mj_setConst(m, world->data());
  world->ResetToHome();
}

}  // namespace mend::sim
