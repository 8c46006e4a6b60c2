// A hand frame: where the hand is and how it points, in the thesis's terms (Fig 3.5).
#ifndef MEND_CORE_OPERATIVE_HAND_FRAME_H_
#define MEND_CORE_OPERATIVE_HAND_FRAME_H_

#include "core/operative/vec3.h"

namespace mend::core {

// Position of the grasp centre (between the finger pads), the approach vector (unit, pointing
// along the fingers) and the sliding vector (unit, the finger motion axis; the *left* finger
// lies in its direction). Coordinates are robot coordinates (the base frame of the arm, which
// is the world frame of the scenes: the vehicle does not move).
struct HandFrame {
  Vec3 position{0, 0, 0};
  Vec3 approach{0, 0, -1};
  Vec3 sliding{0, 1, 0};
};

}  // namespace mend::core

#endif  // MEND_CORE_OPERATIVE_HAND_FRAME_H_
