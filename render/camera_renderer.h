// Renders a model camera off-screen into RGB and metric depth, rows top-down.
#ifndef MEND_RENDER_CAMERA_RENDERER_H_
#define MEND_RENDER_CAMERA_RENDERER_H_

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "render/camera_model.h"

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjData_;
typedef struct mjData_ mjData;

namespace mend::render {

struct CameraImage {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;  // width * height * 3, row 0 at the top
  std::vector<float> depth;        // metres along the optical axis, row 0 at the top; empty
                                   // when the frame was rendered without it
};

// A rectangle of an image in pixels: columns x..x+width-1, rows y..y+height-1 from the top.
struct PixelWindow {
  int x = 0, y = 0, width = 0, height = 0;
  bool operator==(const PixelWindow&) const = default;
};

// What one render draws and reads back.
struct FrameOptions {
  bool depth = true;  // read the depth buffer back (an RGB camera has none: the EYE's pair)
  // by body id: true for a body whose geoms are left out (a belief render shows only what
  // MEND knows); empty: every body is drawn
  std::vector<bool> hidden_bodies;
  // by body id: a translation (m, world frame) added to the body's geoms, so that a belief
  // render draws a body where MEND believes it is (a surveyed station); empty: none
  std::vector<std::array<double, 3>> body_offsets;
  // when set, only this window of the width x height image is rendered, at the image's
  // pixel scale (an off-axis frustum: the same pixels as the full render's, for a fraction
  // of the cost), and the image returned is the window's size
  std::optional<PixelWindow> window;
};

// How images are rendered. Both settings cost speed; anti-aliasing also blurs depth at
// edges by up to 7 mm (platform.md), so the EYE keeps it off.
struct RenderOptions {
  // the lights' shadow maps (about 3x slower per image); a renderer made without them has
  // no shadow map (16 MB at the scenes' shadowsize of 2048, and its making time)
  bool shadows = false;
  int multisamples = -1;  // MSAA samples of the off-screen buffer; -1: the model's offsamples
};

// Owns mujoco's scene and render context for one model. Needs a current GlContext on the
// calling thread, and is used on that thread only. The largest image is the model's
// <visual><global offwidth/offheight>.
class CameraRenderer {
 public:
  // Throws RenderError when the GL context cannot hold mujoco's render context.
  explicit CameraRenderer(const mjModel* model, const RenderOptions& options = {});
  ~CameraRenderer();
  CameraRenderer(const CameraRenderer&) = delete;
  CameraRenderer& operator=(const CameraRenderer&) = delete;

  // Renders camera `camera` (id) of the current state of `data` at width x height. With
  // `pose`, the camera is placed there instead of where the model puts it (a camera whose
  // true pose differs from its calibration). `frame` says what is drawn and read back.
  // Throws RenderError if the size exceeds the off-screen buffer, or `frame.window` is empty
  // or not inside the image.
  CameraImage Render(mjData* data, int camera, int width, int height,
                     const CameraPose* pose = nullptr, const FrameOptions& frame = {});

  // Renders `model` from now on instead of the one it was made for: a copy of the same scene
  // whose sizes, poses or masses differ (the GL context holds only meshes, textures, skins
  // and height fields, which must be the same). False, and nothing changed, when the model
  // has another structure. Saves the 0.1 s of making a context per trial.
  bool Rebind(const mjModel* model);

  // Turns the shadows on or off for the following renders. Throws RenderError for on when
  // the renderer was made without shadows (it has no shadow map).
  void set_shadows(bool on);

  const RenderOptions& options() const { return options_; }
  const mjModel* model() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RenderOptions options_;
};

}  // namespace mend::render

#endif  // MEND_RENDER_CAMERA_RENDERER_H_
