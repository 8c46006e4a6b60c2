// The sub-pixel outline of a blob, row by row: where on each row the object's colour begins
// and ends, placed to a fraction of a pixel from the colour mix of the pixels across the edge.
#ifndef MEND_RENDER_OUTLINE_EDGES_H_
#define MEND_RENDER_OUTLINE_EDGES_H_

#include <opencv2/core.hpp>
#include <vector>

#include "render/colour_segmenter.h"

namespace mend::render {

// By image row: the sub-pixel columns (pixel centres at integers) where the blob's run on
// that row starts and ends; NaN where the row has no blob or no usable edge.
struct OutlineEdges {
  std::vector<double> start, end;
  // columns per row the mask's outline moves there (infinite at the blob's top and bottom)
  std::vector<double> start_slope, end_slope;
};

// The outline of `blob` (a mask of `image`, CV_8UC3). A pixel across an edge mixes the
// object's colour (taken just inside the edge) and the surround's (just outside) by the
// fraction of its area the object covers; the coverages summed over a window that spans the
// edge's whole transition (wider where the outline runs obliquely across the rows) give the
// edge's crossing of the row's centre line. Edges with less than `min_contrast` (RGB levels)
// between the two colours, or too close to the image border or to the run's other end for
// the window, are NaN.
OutlineEdges FindOutlineEdges(const cv::Mat& image, const Blob& blob, double min_contrast);

}  // namespace mend::render

#endif  // MEND_RENDER_OUTLINE_EDGES_H_
