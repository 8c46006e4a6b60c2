// The hand as the stereo pair sees it, for LOCATE-RELATIVE-TO-HAND: the hand's predicted
// appearance (rendered with the arm where its potentiometers say) is found in the observed
// images, and the 3-D offset between the two views is the eye's error at the hand.
#ifndef MEND_RENDER_HAND_LOCATOR_H_
#define MEND_RENDER_HAND_LOCATOR_H_

#include <string>

#include "core/operative/vec3.h"
#include "render/stereo_capture.h"

namespace mend::render {

struct HandLocatorOptions {
  double radius = 0.11;  // m around the believed grasp point that count as the hand
  int search_px = 30;    // how far (pixels) the observed hand may be from the prediction
  int min_pixels = 40;   // fewer predicted hand pixels in an image: the hand is not in view
};

struct HandOffset {
  bool seen = false;
  core::Vec3 offset{0, 0, 0};  // where the hand is seen minus where it is believed (m)
  std::string why;             // when not seen
  int pixels = 0;              // predicted hand pixels used, both images
};

// `expected`: the pair rendered with the arm at its believed pose (and nothing else near
// it); `seen`: the observed pair; both through the same (believed) calibration. The hand's
// pixels are those of `expected` whose 3-D points lie within options.radius of `hand` (the
// believed grasp point). For each image, the hand's masked template is matched in `seen`
// (sum of squared differences, sub-pixel), and each hand pixel's 3-D point in `seen` (at the
// matched pixel, observed depth) is compared with its point in `expected`; the median of
// those differences is the offset.
HandOffset MeasureHandOffset(const StereoPair& seen, const StereoPair& expected,
                             const core::Vec3& hand, const HandLocatorOptions& options = {});

}  // namespace mend::render

#endif  // MEND_RENDER_HAND_LOCATOR_H_
