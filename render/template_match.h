// Masked template matching between a predicted and an observed image: how far the pixels of
// a predicted part (the hand) have moved in the observed image.
#ifndef MEND_RENDER_TEMPLATE_MATCH_H_
#define MEND_RENDER_TEMPLATE_MATCH_H_

#include <opencv2/core.hpp>
#include <optional>

namespace mend::render {

// The shift (dx, dy), |dx|, |dy| <= `search` pixels, that best moves the pixels of `mask`
// (CV_8U) of `expected` onto `seen` (both CV_8U grey, same size): the least mean squared
// difference, searched at half resolution first when `search` is large and refined at full
// resolution, to a fraction of a pixel by a parabola per axis. Nothing for an empty mask, or
// when the best shift pushes most of the template out of the image.
std::optional<cv::Point2d> MatchMaskedTemplate(const cv::Mat& seen, const cv::Mat& expected,
                                               const cv::Mat& mask, int search);

}  // namespace mend::render

#endif  // MEND_RENDER_TEMPLATE_MATCH_H_
