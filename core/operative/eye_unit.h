// The EYE operative module as MEND sees it: LOCATE answers with an object descriptor estimate.
#ifndef MEND_CORE_OPERATIVE_EYE_UNIT_H_
#define MEND_CORE_OPERATIVE_EYE_UNIT_H_

#include <string>

#include "core/operative/completion.h"
#include "core/operative/vec3.h"

namespace mend::core {

// What LOCATE found out about an object (thesis 3.3, object descriptor): estimates, never
// ground truth.
struct LocateResult {
  Completion completion = Completion::kCompleted;  // kNotFound when the object is not seen
  Vec3 location{0, 0, 0};                          // centre of the object, robot coordinates (m)
  Vec3 orientation{1, 0, 0};                       // unit axis of the longest horizontal dimension
  Vec3 grasp_direction{0, 1, 0};  // unit horizontal axis to close the fingers along
  double width = 0;               // extent along the grasp direction (m)
  double height = 0;              // vertical extent (m)
  double support_level = 0;       // height of the surface it rests on (m)
  std::string detail;             // free text for traces
};

// Implemented in sim/ (physics, rendering) and by scripted modules in tests.
class EyeUnit {
 public:
  virtual ~EyeUnit() = default;

  // LOCATE(object): find `object` (a scene name such as "ROCK1") from the stereo pair.
  virtual LocateResult Locate(const std::string& object) = 0;

  // LOCATE-RELATIVE-TO-HAND(object): measure the object relative to the hand, which must be
  // near it, and add that to the hand position the potentiometers give.
  virtual LocateResult LocateRelativeToHand(const std::string& object) = 0;
};

}  // namespace mend::core

#endif  // MEND_CORE_OPERATIVE_EYE_UNIT_H_
