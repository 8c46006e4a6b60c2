// Records rendered frames into a video file (OpenCV VideoWriter): MJPG in .avi, mp4v in .mp4
// where the codec exists.
#ifndef MEND_RENDER_VIDEO_RECORDER_H_
#define MEND_RENDER_VIDEO_RECORDER_H_

#include <memory>
#include <string>

#include "render/camera_renderer.h"

namespace mend::render {

class VideoRecorder {
 public:
  // Opens `path` for frames of width x height at `fps`. Throws WriteError (image_io.h) when
  // the file cannot be opened or the extension has no codec.
  VideoRecorder(const std::string& path, int width, int height, double fps = 30);
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  // Appends one frame; it must have the size given at construction. Throws WriteError.
  void AddFrame(const CameraImage& frame);

  // Finishes the file (also done by the destructor).
  void Close();

  int frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
  int frames_ = 0;
};

}  // namespace mend::render

#endif  // MEND_RENDER_VIDEO_RECORDER_H_
