// The hand as the stereo pair sees it, for LOCATE-RELATIVE-TO-HAND: the hand's predicted
// appearance (rendered with the arm where its potentiometers say) is found in both observed
// images, and the two image shifts, triangulated, give the 3-D offset between where the eye
// sees the hand and where it is believed to be: the eye's error at the hand.
#ifndef MEND_RENDER_HAND_LOCATOR_H_
#define MEND_RENDER_HAND_LOCATOR_H_

#include <string>

#include "core/operative/vec3.h"
#include "render/stereo_capture.h"

namespace mend::render {

struct HandLocatorOptions {
  double radius = 0.11;       // m around the believed grasp point that count as the hand
  double search_rad = 0.105;  // how far (angle) the observed hand may be from the prediction
  int min_pixels = 40;        // fewer predicted hand pixels in an image: the hand is not in view
};

struct HandOffset {
  bool seen = false;
  core::Vec3 offset{0, 0, 0};  // where the hand is seen minus where it is believed (m)
  std::string why;             // when not seen
  int pixels = 0;              // predicted hand pixels used, both images
  std::array<double, 2> left_shift{}, right_shift{};  // image shifts (pixels), seen - predicted
};

// `expected`: the pair rendered with the arm at its believed pose (MEND's own prediction,
// with its depth); `seen`: the observed pair (RGB only: its depth is not read); both through
// the same (believed) calibration. The hand's pixels are those of `expected` whose 3-D
// points lie within options.radius of `hand` (the believed grasp point). In each image the
// hand's masked template is matched in `seen` (sum of squared differences, coarse to fine,
// sub-pixel); the hand's predicted centre, moved by the two shifts, is triangulated, and the
// offset is that point minus the prediction triangulated the same way.
HandOffset MeasureHandOffset(const StereoPair& seen, const StereoPair& expected,
                             const core::Vec3& hand, const HandLocatorOptions& options = {});

}  // namespace mend::render

#endif  // MEND_RENDER_HAND_LOCATOR_H_
