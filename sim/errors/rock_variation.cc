#include "sim/errors/rock_variation.h"

#include <mujoco/mujoco.h>

#include <cmath>

namespace mend::sim {
namespace {

constexpr double kAnchoredDamping = 1e5;  // N s/m, N m s/rad
constexpr double kAnchoredFriction = 8;
constexpr int kRockPriority = 10;    // above every geom of the scenes (default 0)
constexpr int kGroundPriority = 11;  // above a slippery rock's

// The rock's own friction governs its contacts: MuJoCo otherwise takes the larger of the two
// geoms' coefficients, so the pads' 1.5 would hide a slippery rock.
void SetFriction(mjModel* m, int body, double friction) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != body) continue;
    m->geom_friction[3 * g] = friction;
    m->geom_priority[g] = kRockPriority;
  }
}

// A new box size: geom extents and bounding sphere, mass by volume, box inertia, and the
// rest height in qpos0 (the free joint's z).
void SetSize(mjModel* m, int body, const core::Vec3& half) {
  const int geom = m->body_geomadr[body];
  double* size = m->geom_size + 3 * geom;
  const double scale = (half[0] * half[1] * half[2]) / (size[0] * size[1] * size[2]);
  for (int i = 0; i < 3; ++i) size[i] = half[i];
  m->geom_rbound[geom] = std::sqrt(half[0] * half[0] + half[1] * half[1] + half[2] * half[2]);
  m->body_mass[body] *= scale;
  const double mass = m->body_mass[body];
  const double x2 = 4 * half[0] * half[0], y2 = 4 * half[1] * half[1], z2 = 4 * half[2] * half[2];
  m->body_inertia[3 * body + 0] = mass * (y2 + z2) / 12;
  m->body_inertia[3 * body + 1] = mass * (x2 + z2) / 12;
  m->body_inertia[3 * body + 2] = mass * (x2 + y2) / 12;
  const int joint = m->body_jntadr[body];
  if (joint >= 0 && m->jnt_type[joint] == mjJNT_FREE) {
    m->qpos0[m->jnt_qposadr[joint] + 2] = half[2] + 0.0005;
  }
}

}  // namespace

void ApplyRockVariation(World* world, int body, const RockVariation& variation) {
  mjModel* m = world->mutable_model();
  if (variation.size) SetSize(m, body, *variation.size);
  if (variation.mass) {
    const double scale = *variation.mass / m->body_mass[body];
    m->body_mass[body] = *variation.mass;
    for (int i = 0; i < 3; ++i) m->body_inertia[3 * body + i] *= scale;
  }
  if (variation.friction) {
    SetFriction(m, body, *variation.friction);
    // a wet rock on dry ground: the ground's own friction still governs where the rock rests
    const int ground = mj_name2id(m, mjOBJ_GEOM, "ground");
    if (ground >= 0) m->geom_priority[ground] = kGroundPriority;
  }
  if (variation.anchored) {
    // the free joint's six dofs so heavily damped that the arm's forces move the rock by
    // fractions of a millimetre per second: effectively fixed, with contacts unchanged
    const int dof = m->body_dofadr[body];
    for (int i = 0; i < m->body_dofnum[body]; ++i) m->dof_damping[dof + i] = kAnchoredDamping;
    SetFriction(m, body, kAnchoredFriction);
  }
  // the contact solver's regularisation depends on the masses: recompute it (this puts the
  // state back to qpos0, so the robot goes home again)
  if (variation.mass || variation.size) mj_setConst(m, world->data());
  world->ResetToHome();
}

}  // namespace mend::sim
