// LOCATE's vision: the object descriptor of a coloured object from a stereo pair, with the
// visible-surface bias corrected from the estimated dimensions and support level.
#ifndef MEND_RENDER_OBJECT_LOCATOR_H_
#define MEND_RENDER_OBJECT_LOCATOR_H_

#include <string>

#include "core/operative/eye_unit.h"
#include "render/colour_class.h"
#include "render/stereo_capture.h"

namespace mend::render {

struct LocatorOptions {
  int min_pixels = 12;    // fewer pixels of the colour in an image: not seen
  int ring_inner_px = 2;  // the ring around the blob where the support is measured
  int ring_outer_px = 7;
  double max_disagreement = 0.05;  // m between the stereo and the depth centroid
  double edge_growth_px = 0.0;     // pixels added to each footprint dimension
};

// What the pair shows of the object, before and after the bias correction.
struct ObjectEstimate {
  core::LocateResult result;      // the descriptor (completion kNotFound with the reason)
  core::Vec3 visible_centroid{};  // mean of the visible surface points (biased)
  core::Vec3 stereo_centroid{};   // the blob centroids triangulated by disparity
  int left_pixels = 0, right_pixels = 0;
};

// Finds the object of colour `colour` (named `name` in the messages) in both images, takes
// the 3-D points of its pixels from each camera's depth through the believed calibration,
// and fits the descriptor: support level from the ring of ground around the blob, height
// from the top surface, the footprint rectangle (centre, longest horizontal axis, width
// across it) from the points' horizontal projection. The centre is then the footprint's
// centre at half height above the support, not the centroid of what is visible.
ObjectEstimate LocateObject(const StereoPair& pair, const ColourClass& colour,
                            const std::string& name, const LocatorOptions& options = {});

}  // namespace mend::render

#endif  // MEND_RENDER_OBJECT_LOCATOR_H_
