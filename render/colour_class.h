// A colour class: the hue, saturation and value ranges that pick out an object in an image.
#ifndef MEND_RENDER_COLOUR_CLASS_H_
#define MEND_RENDER_COLOUR_CLASS_H_

#include <array>

namespace mend::render {

// In OpenCV's HSV units (hue 0-180, saturation and value 0-255). The hue range may wrap
// around red: hue_low > hue_high means [hue_low, 180) or [0, hue_high].
struct ColourClass {
  int hue_low = 0, hue_high = 180;
  int saturation_low = 0, saturation_high = 255;
  int value_low = 0, value_high = 255;
};

// The class of a painted object of colour `rgb` (0-1): its hue +-10 units, strongly
// saturated, not in deep shade.
ColourClass SaturatedColourClass(const std::array<double, 3>& rgb);

}  // namespace mend::render

#endif  // MEND_RENDER_COLOUR_CLASS_H_
