#include "sim/physics/contacts.h"

#include <mujoco/mujoco.h>

namespace mend::sim {
namespace {

int RequireGeom(const World& world, const char* name, const char* role) {
  const int id = mj_name2id(world.model(), mjOBJ_GEOM, name);
  if (id < 0) {
    throw ModelError(world.path() + ": error: the model has no geom '" + name + "' (" + role + ")");
  }
  return id;
}

}  // namespace

HandGeoms RequireHandGeoms(const World& world) {
  return {RequireGeom(world, "pad_left", "the left finger pad"),
          RequireGeom(world, "pad_right", "the right finger pad"),
          RequireGeom(world, "palm", "the palm")};
}

bool InContact(const World& world, int a, int b) {
  const mjData* d = world.data();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if ((c.geom1 == a && c.geom2 == b) || (c.geom1 == b && c.geom2 == a)) return true;
  }
  return false;
}

bool TouchesBody(const World& world, int geom, int body) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if ((c.geom1 == geom && m->geom_bodyid[c.geom2] == body) ||
        (c.geom2 == geom && m->geom_bodyid[c.geom1] == body)) {
      return true;
    }
  }
  return false;
}

HandContacts RockContacts(const World& world, const HandGeoms& hand, int rock_body) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  HandContacts contacts;
  contacts.left = TouchesBody(world, hand.pad_left, rock_body);
  contacts.right = TouchesBody(world, hand.pad_right, rock_body);
  contacts.palm = TouchesBody(world, hand.palm, rock_body);
  // the arm is the kinematic tree the hand hangs in
  const int arm_root = m->body_rootid[m->geom_bodyid[hand.palm]];
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    int other = -1;
    if (m->geom_bodyid[c.geom1] == rock_body) other = c.geom2;
    if (m->geom_bodyid[c.geom2] == rock_body) other = c.geom1;
    if (other < 0 || other == hand.pad_left || other == hand.pad_right || other == hand.palm) {
      continue;
    }
    const int body = m->geom_bodyid[other];
    if (body == 0 || m->body_rootid[body] != arm_root) continue;
    const char* name = mj_id2name(m, mjOBJ_BODY, body);
    const std::string text = name ? name : "body " + std::to_string(body);
    if ((" " + contacts.other + " ").find(" " + text + " ") == std::string::npos) {
      contacts.other += (contacts.other.empty() ? "" : " ") + text;
    }
  }
  return contacts;
}

std::string DescribeContacts(const HandContacts& contacts) {
  std::string text = "contacts with the rock:";
  if (contacts.left) text += " left pad";
  if (contacts.right) text += " right pad";
  if (contacts.palm) text += " palm";
  if (!contacts.other.empty()) text += " " + contacts.other;
  if (!contacts.left && !contacts.right && !contacts.palm && contacts.other.empty()) {
    text += " none";
  }
  return text;
}

}  // namespace mend::sim
