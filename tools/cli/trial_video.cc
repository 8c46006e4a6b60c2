#include "tools/cli/trial_video.h"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <filesystem>

#include "render/gl_context.h"
#include "render/image_io.h"
#include "tools/campaign/io/usage_error.h"

namespace mend::tools {

namespace {

// Beside `path`, with its extension kept (OpenCV picks the container from it).
std::string TemporaryPath(const std::string& path) {
  std::filesystem::path p(path);
  return (p.parent_path() /
          ("." + p.stem().string() + ".tmp-" + std::to_string(getpid()) + p.extension().string()))
      .string();
}

}  // namespace

TrialVideo::TrialVideo(std::string path, double fps, int width, int height)
    : path_(std::move(path)),
      temp_path_(TemporaryPath(path_)),
      fps_(fps),
      width_(width),
      height_(height) {
  // open now, so a bad path is reported before the trial runs
  try {
    recorder_ = std::make_unique<render::VideoRecorder>(temp_path_, width_, height_, fps_);
  } catch (const render::WriteError& e) {
    throw campaign::UsageError("--video " + path_ + ": " + e.what());
  }
}

TrialVideo::~TrialVideo() {
  if (!finished_) {
    recorder_.reset();
    std::error_code ignored;
    std::filesystem::remove(temp_path_, ignored);  // never leave a half-written video
  }
}

void TrialVideo::OnStep(sim::World& world) {
  const double time = world.data()->time;
  if (time + 1e-9 < next_frame_time_) return;
  next_frame_time_ = time + 1.0 / fps_;
  try {
    if (!renderer_) {
      render::EnsureThreadGlContext();
      renderer_ = std::make_unique<render::CameraRenderer>(world.model());
    }
    recorder_->AddFrame(renderer_->Render(world.data(), world.index().overview, width_, height_));
  } catch (const render::WriteError& e) {
    throw campaign::UsageError(std::string("--video: ") + e.what());
  }
}

void TrialVideo::Finish() {
  recorder_->Close();
  std::error_code ec;
  std::filesystem::rename(temp_path_, path_, ec);
  if (ec) throw campaign::UsageError("cannot write " + path_ + ": " + ec.message());
  finished_ = true;
}

}  // namespace mend::tools
