// Colour segmentation of rendered images: which pixels have an object's distinguishing colour,
// and the biggest connected blob of them.
#ifndef MEND_RENDER_COLOUR_SEGMENTER_H_
#define MEND_RENDER_COLOUR_SEGMENTER_H_

#include <opencv2/core.hpp>
#include <optional>

#include "render/camera_renderer.h"
#include "render/colour_class.h"

namespace mend::render {

// 255 where the pixel of `rgb` (CV_8UC3) is of `colour`, 0 elsewhere; only inside `region`
// when given.
cv::Mat SegmentColour(const cv::Mat& rgb, const ColourClass& colour,
                      const cv::Rect* region = nullptr);

// The same on a rendered image.
cv::Mat SegmentColour(const CameraImage& image, const ColourClass& colour,
                      const cv::Rect* region = nullptr);

struct Blob {
  cv::Mat mask;  // 255 on the blob's pixels
  cv::Rect box;
  int area = 0;
  cv::Point2d centroid;
  bool touches_border = false;
};

// The largest 8-connected blob of `mask` with at least `min_area` pixels.
std::optional<Blob> LargestBlob(const cv::Mat& mask, int min_area);

}  // namespace mend::render

#endif  // MEND_RENDER_COLOUR_SEGMENTER_H_
