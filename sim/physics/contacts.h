// Reading the hand's contacts with a rock out of mjData: which pads, the palm, or some other
// arm part touch it. For physics set-ups and scoring only (uses truth).
#ifndef MEND_SIM_PHYSICS_CONTACTS_H_
#define MEND_SIM_PHYSICS_CONTACTS_H_

#include <string>

#include "sim/physics/world.h"

namespace mend::sim {

// The geoms of the hand that come down on things, by name from the model.
struct HandGeoms {
  int pad_left = -1, pad_right = -1, palm = -1;  // geom ids
};

// Looks up `pad_left`, `pad_right` and `palm`. Throws ModelError naming the file and the
// missing geom.
HandGeoms RequireHandGeoms(const World& world);

// Whether geoms `a` and `b` touch in the current contacts (after a step or Forward).
bool InContact(const World& world, int a, int b);

// Whether geom `geom` touches any geom of body `body`.
bool TouchesBody(const World& world, int geom, int body);

// Which parts of the hand touch a rock.
struct HandContacts {
  bool left = false, right = false, palm = false;  // pad_left, pad_right, palm
  std::string
      other;  // the other arm bodies touching it, e.g. "hand wrist_pitch_link"; empty if none
};

// The hand's contacts with body `rock_body` (an id from RequireBody).
HandContacts RockContacts(const World& world, const HandGeoms& hand, int rock_body);

// E.g. "contacts with the rock: left pad palm", or "... none".
std::string DescribeContacts(const HandContacts& contacts);

}  // namespace mend::sim

#endif  // MEND_SIM_PHYSICS_CONTACTS_H_
