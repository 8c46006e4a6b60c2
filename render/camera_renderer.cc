#include "render/camera_renderer.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <string>

#include "render/gl_context.h"

namespace mend::render {

struct CameraRenderer::Impl {
  const mjModel* model;
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
};

CameraRenderer::CameraRenderer(const mjModel* model) : impl_(std::make_unique<Impl>()) {
  impl_->model = model;
  mjv_defaultScene(&impl_->scene);
  mjv_defaultCamera(&impl_->camera);
  mjv_defaultOption(&impl_->option);
  mjr_defaultContext(&impl_->context);
  mjv_makeScene(model, &impl_->scene, 2000);
  mjr_makeContext(model, &impl_->context, mjFONTSCALE_100);
  if (impl_->context.offWidth == 0) {
    mjv_freeScene(&impl_->scene);
    mjr_freeContext(&impl_->context);
    throw RenderError("mujoco could not create its off-screen framebuffer");
  }
  // with OSMesa the current buffer starts as the window buffer (platform.md)
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->context);
}

CameraRenderer::~CameraRenderer() {
  mjv_freeScene(&impl_->scene);
  mjr_freeContext(&impl_->context);
}

CameraImage CameraRenderer::Render(mjData* data, int camera, int width, int height) {
  if (width > impl_->context.offWidth || height > impl_->context.offHeight) {
    throw RenderError("image " + std::to_string(width) + "x" + std::to_string(height) +
                      " exceeds the off-screen buffer " + std::to_string(impl_->context.offWidth) +
                      "x" + std::to_string(impl_->context.offHeight) +
                      " (raise <visual><global offwidth offheight>)");
  }
  const mjModel* m = impl_->model;
  impl_->camera.type = mjCAMERA_FIXED;
  impl_->camera.fixedcamid = camera;
  mjv_updateScene(m, data, &impl_->option, nullptr, &impl_->camera, mjCAT_ALL, &impl_->scene);
  mjrRect viewport{0, 0, width, height};
  mjr_render(viewport, &impl_->scene, &impl_->context);

  CameraImage image;
  image.width = width;
  image.height = height;
  std::vector<unsigned char> rgb(width * height * 3);
  std::vector<float> depth(width * height);
  mjr_readPixels(rgb.data(), depth.data(), viewport, &impl_->context);
  // mjr_readPixels gives rows bottom-up; depth is the [0,1] buffer value
  const double extent = m->stat.extent;
  const double znear = m->vis.map.znear * extent, zfar = m->vis.map.zfar * extent;
  image.rgb.resize(rgb.size());
  image.depth.resize(depth.size());
  for (int row = 0; row < height; ++row) {
    const int from = height - 1 - row;
    std::copy_n(rgb.begin() + from * width * 3, width * 3, image.rgb.begin() + row * width * 3);
    for (int col = 0; col < width; ++col) {
      const double d = depth[from * width + col];
      image.depth[row * width + col] =
          static_cast<float>(znear * zfar / (zfar - d * (zfar - znear)));
    }
  }
  return image;
}

}  // namespace mend::render
