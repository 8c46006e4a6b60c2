// Physical properties of a rock that make a task fail: too heavy, too slippery, immovable.
// An error source of the world, applied to the model before a trial (design.md section 3).
#ifndef MEND_SIM_ERRORS_ROCK_VARIATION_H_
#define MEND_SIM_ERRORS_ROCK_VARIATION_H_

#include <optional>

#include "core/operative/vec3.h"
#include "sim/physics/world.h"

namespace mend::sim {

struct RockVariation {
  std::optional<double> mass;      // kg (the inertia is scaled with it)
  std::optional<double> friction;  // sliding friction of its contacts with the robot (the
                                   // ground keeps its own: a wet rock on dry ground)
  bool anchored = false;           // fixed in the ground: the rock cannot move at all
  // Half extents of its box geom (m): a rock too wide, too tall or too long; the mass follows
  // the volume (same density) unless `mass` is given, and it rests on the ground.
  std::optional<core::Vec3> size;

  bool none() const { return !mass && !friction && !anchored && !size; }
};

// Applies `variation` to free body `body` of `world`'s model and resets the world to its home
// state. Anchoring models a rock wedged in the ground: its free joint damped so heavily it
// cannot move, and a rough surface so the fingers' grip holds while the arm
// strains against it (friction 8, with the rock's own coefficient governing its contacts).
void ApplyRockVariation(World* world, int body, const RockVariation& variation);

}  // namespace mend::sim

#endif  // MEND_SIM_ERRORS_ROCK_VARIATION_H_
