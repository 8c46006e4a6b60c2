// Renders a model camera off-screen into RGB and metric depth, rows top-down.
#ifndef MEND_RENDER_CAMERA_RENDERER_H_
#define MEND_RENDER_CAMERA_RENDERER_H_

#include <memory>
#include <vector>

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjData_;
typedef struct mjData_ mjData;

namespace mend::render {

struct CameraImage {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;  // width * height * 3, row 0 at the top
  std::vector<float> depth;        // metres along the optical axis, row 0 at the top
};

// Owns mujoco's scene and render context for one model. Needs a current GlContext on the
// calling thread. The largest image is the model's <visual><global offwidth/offheight>.
class CameraRenderer {
 public:
  // Throws RenderError when the GL context cannot hold mujoco's render context.
  explicit CameraRenderer(const mjModel* model);
  ~CameraRenderer();
  CameraRenderer(const CameraRenderer&) = delete;
  CameraRenderer& operator=(const CameraRenderer&) = delete;

  // Renders camera `camera` (id) of the current state of `data` at width x height.
  // Throws RenderError if the size exceeds the off-screen buffer.
  CameraImage Render(mjData* data, int camera, int width, int height);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mend::render

#endif  // MEND_RENDER_CAMERA_RENDERER_H_
