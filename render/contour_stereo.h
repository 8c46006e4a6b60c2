// Stereo matching of an object's outline: in a rectified pair, the left and right ends of the
// object's blob on each row are the same 3-D edge of the object seen by both cameras; their
// sub-pixel columns give the disparity, hence the depth, of the outline row by row.
#ifndef MEND_RENDER_CONTOUR_STEREO_H_
#define MEND_RENDER_CONTOUR_STEREO_H_

#include <vector>

#include "core/operative/vec3.h"
#include "render/colour_segmenter.h"
#include "render/stereo_rectifier.h"

namespace mend::render {

struct ContourStereoOptions {
  // an outline that runs more columns per row than this in either image is ill-posed along
  // the rows (near-horizontal edges run along the epipolar lines): those rows are left out
  double max_slope = 4.0;
  double min_contrast = 25;  // RGB levels between the object and its surround at an edge
  // each end's disparities are smoothed along its rows: a line through the neighbours within
  // smooth_rows rows that lie within max_outlier px of their median, at least min_neighbours
  // of them (the point itself included)
  int smooth_rows = 3;
  double max_outlier = 0.75;
  int min_neighbours = 3;
  // the outline's depth is continuous: between matched rows the disparity may change by
  // max_step px, and max_step_per_row px more for each row skipped
  double max_step = 0.5, max_step_per_row = 0.2;
};

// One matched outline point.
struct ContourPoint {
  core::Vec3 world{};     // triangulated through the rectified calibration
  double u = 0, v = 0;    // sub-pixel column and row in the rectified left image
  double disparity = 0;   // pixels
  bool left_end = false;  // the left end of its row (else the right end)
};

// The outline points of the object whose blobs in the rectified images are `left` and
// `right` (masks of `rectified.left` and `.right`). Each edge is placed to a fraction of a
// pixel from the colour mix of its pixels between the object's colour just inside and the
// surround's just outside (the pixels integrate the scene over their area); each end's
// disparities are then smoothed along the rows, and rows that disagree with their neighbours
// are dropped.
std::vector<ContourPoint> MatchContours(const RectifiedPair& rectified, const Blob& left,
                                        const Blob& right,
                                        const ContourStereoOptions& options = {});

}  // namespace mend::render

#endif  // MEND_RENDER_CONTOUR_STEREO_H_
