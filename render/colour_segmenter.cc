#include "render/colour_segmenter.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace mend::render {

ColourClass SaturatedColourClass(const std::array<double, 3>& rgb) {
  cv::Mat3f pixel(1, 1, cv::Vec3f(rgb[0], rgb[1], rgb[2]));
  cv::Mat3f hsv;
  cv::cvtColor(pixel, hsv, cv::COLOR_RGB2HSV);  // float: hue in degrees
  const int hue = static_cast<int>(std::lround(hsv(0, 0)[0] / 2.0)) % 180;
  ColourClass colour;
  colour.hue_low = (hue - 10 + 180) % 180;
  colour.hue_high = (hue + 10) % 180;
  colour.saturation_low = 140;
  colour.value_low = 50;
  return colour;
}

cv::Mat SegmentColour(const CameraImage& image, const ColourClass& colour, const cv::Rect* region) {
  const cv::Mat rgb(image.height, image.width, CV_8UC3,
                    const_cast<unsigned char*>(image.rgb.data()));
  return SegmentColour(rgb, colour, region);
}

cv::Mat SegmentColour(const cv::Mat& rgb, const ColourClass& colour, const cv::Rect* region) {
  cv::Rect area(0, 0, rgb.cols, rgb.rows);
  if (region != nullptr) area &= *region;
  cv::Mat mask = cv::Mat::zeros(rgb.rows, rgb.cols, CV_8U);
  if (area.empty()) return mask;
  cv::Mat hsv;
  cv::cvtColor(rgb(area), hsv, cv::COLOR_RGB2HSV);
  const cv::Scalar low_sv(0, colour.saturation_low, colour.value_low);
  const cv::Scalar high_sv(180, colour.saturation_high, colour.value_high);
  cv::Mat out = mask(area);
  if (colour.hue_low <= colour.hue_high) {
    cv::inRange(hsv, cv::Scalar(colour.hue_low, low_sv[1], low_sv[2]),
                cv::Scalar(colour.hue_high, high_sv[1], high_sv[2]), out);
  } else {
    cv::Mat upper;
    cv::inRange(hsv, cv::Scalar(colour.hue_low, low_sv[1], low_sv[2]), high_sv, upper);
    cv::inRange(hsv, low_sv, cv::Scalar(colour.hue_high, high_sv[1], high_sv[2]), out);
    out |= upper;
  }
  return mask;
}

std::optional<Blob> LargestBlob(const cv::Mat& mask, int min_area) {
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = -1;
  for (int label = 1; label < count; ++label) {
    const int area = stats.at<int>(label, cv::CC_STAT_AREA);
    if (area >= min_area && (best < 0 || area > stats.at<int>(best, cv::CC_STAT_AREA))) {
      best = label;
    }
  }
  if (best < 0) return std::nullopt;
  Blob blob;
  blob.mask = labels == best;
  blob.area = stats.at<int>(best, cv::CC_STAT_AREA);
  blob.box =
      cv::Rect(stats.at<int>(best, cv::CC_STAT_LEFT), stats.at<int>(best, cv::CC_STAT_TOP),
               stats.at<int>(best, cv::CC_STAT_WIDTH), stats.at<int>(best, cv::CC_STAT_HEIGHT));
  blob.centroid = {centroids.at<double>(best, 0), centroids.at<double>(best, 1)};
  blob.touches_border = blob.box.x == 0 || blob.box.y == 0 || blob.box.br().x >= mask.cols ||
                        blob.box.br().y >= mask.rows;
  return blob;
}

}  // namespace mend::render
