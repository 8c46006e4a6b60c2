// Recording a trial from the overview camera, frame by frame as the physics steps.
#ifndef MEND_TOOLS_CLI_TRIAL_VIDEO_H_
#define MEND_TOOLS_CLI_TRIAL_VIDEO_H_

#include <memory>
#include <string>

#include "render/camera_renderer.h"
#include "render/video_recorder.h"
#include "sim/physics/world.h"

namespace mend::tools {

// Renders the overview camera every 1/fps seconds of simulated time into an MJPG .avi.
// The file is opened at construction (UsageError for a bad path) under a temporary name and
// renamed to its path by Finish(): an interrupted trial leaves no half-written video.
class TrialVideo {
 public:
  explicit TrialVideo(std::string path, double fps = 30, int width = 640, int height = 480);
  ~TrialVideo();

  // The step hook: adds a frame when a frame period has passed.
  void OnStep(sim::World& world);

  // Closes the file and moves it to its path. Throws UsageError when that fails.
  void Finish();

  int frames() const { return recorder_->frames(); }

 private:
  std::string path_;
  std::string temp_path_;
  double fps_;
  int width_, height_;
  double next_frame_time_ = 0;
  bool finished_ = false;
  std::unique_ptr<render::CameraRenderer> renderer_;
  std::unique_ptr<render::VideoRecorder> recorder_;
};

}  // namespace mend::tools

#endif  // MEND_TOOLS_CLI_TRIAL_VIDEO_H_
