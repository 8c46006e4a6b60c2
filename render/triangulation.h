// Triangulation of one point seen by two calibrated cameras.
#ifndef MEND_RENDER_TRIANGULATION_H_
#define MEND_RENDER_TRIANGULATION_H_

#include <array>

#include "core/operative/vec3.h"
#include "render/camera_model.h"

namespace mend::render {

// The world point seen at pixel `left_pixel` (column, row) by `left` and at `right_pixel` by
// `right`: the midpoint of the shortest segment between the two pixel rays.
core::Vec3 Triangulate(const PinholeCamera& left, const std::array<double, 2>& left_pixel,
                       const PinholeCamera& right, const std::array<double, 2>& right_pixel);

}  // namespace mend::render

#endif  // MEND_RENDER_TRIANGULATION_H_
