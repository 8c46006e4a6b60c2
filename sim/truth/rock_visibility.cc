#include "sim/truth/rock_visibility.h"

#include <mujoco/mujoco.h>

namespace mend::sim {

double HiddenByRobot(const World& world, const GeomShape& rock, int rock_geom,
                     const core::Vec3& camera, int camera_id) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const int head = m->cam_bodyid[camera_id];
  const int head_parent = m->body_parentid[head];
  const int robot = m->body_rootid[head];
  const mjtByte groups[mjNGROUP] = {1, 1, 1, 0, 0, 0};
  int hidden = 0, points = 0;
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      for (int k = -1; k <= 1; ++k) {
        const double local[3] = {0.8 * i * rock.size[0], 0.8 * j * rock.size[1],
                                 0.8 * k * rock.size[2]};
        core::Vec3 point = rock.centre;
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 3; ++c) point[r] += rock.xmat[3 * r + c] * local[c];
        }
        ++points;
        // march past the head's own geoms: the cameras sit at its face
        mjtNum from[3] = {camera[0], camera[1], camera[2]};
        for (int tries = 0; tries < 8; ++tries) {
          const mjtNum to[3] = {point[0] - from[0], point[1] - from[1], point[2] - from[2]};
          int geom = -1;
          const mjtNum x = mj_ray(m, d, from, to, groups, 1, head, &geom);
          if (geom < 0 || geom == rock_geom || x >= 1) break;
          const int body = m->geom_bodyid[geom];
          if (body == head_parent) {
            for (int r = 0; r < 3; ++r) from[r] += (x + 1e-6) * to[r];
            continue;
          }
          if (m->body_rootid[body] == robot) ++hidden;
          break;
        }
      }
    }
  }
  return static_cast<double>(hidden) / points;
}

}  // namespace mend::sim
