#include "render/video_recorder.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "render/image_io.h"

namespace mend::render {

struct VideoRecorder::Impl {
  cv::VideoWriter writer;
  std::string path;
};

VideoRecorder::VideoRecorder(const std::string& path, int width, int height, double fps)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  impl_->path = path;
  const bool mp4 = path.size() >= 4 && path.compare(path.size() - 4, 4, ".mp4") == 0;
  const int codec = mp4 ? cv::VideoWriter::fourcc('m', 'p', '4', 'v')
                        : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  if (!impl_->writer.open(path, cv::CAP_OPENCV_MJPEG * !mp4 + cv::CAP_ANY * mp4, codec, fps,
                          cv::Size(width, height))) {
    throw WriteError("cannot open video " + path + (mp4 ? " (no mp4 codec? use .avi)" : ""));
  }
}

VideoRecorder::~VideoRecorder() {
  Close();
}

void VideoRecorder::AddFrame(const CameraImage& frame) {
  if (frame.width != width_ || frame.height != height_) {
    throw WriteError("video " + impl_->path + ": frame " + std::to_string(frame.width) + "x" +
                     std::to_string(frame.height) + " but the video is " + std::to_string(width_) +
                     "x" + std::to_string(height_));
  }
  cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<unsigned char*>(frame.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  impl_->writer.write(bgr);
  ++frames_;
}

void VideoRecorder::Close() {
  if (impl_->writer.isOpened()) impl_->writer.release();
}

}  // namespace mend::render
