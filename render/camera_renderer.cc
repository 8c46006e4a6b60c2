#include "render/camera_renderer.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <string>

#include "render/gl_context.h"

namespace mend::render {

struct CameraRenderer::Impl {
  const mjModel* model;
  std::array<int, 6> structure;  // what the context holds of the model (Rebind checks it)
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
};

namespace {

std::array<int, 6> Structure(const mjModel* m) {
  return {m->nbody, m->ngeom, m->nmesh, m->ntex, m->nskin, m->nhfield};
}

}  // namespace

CameraRenderer::CameraRenderer(const mjModel* model, const RenderOptions& options)
    : impl_(std::make_unique<Impl>()), options_(options) {
  impl_->model = model;
  impl_->structure = Structure(model);
  mjv_defaultScene(&impl_->scene);
  mjv_defaultCamera(&impl_->camera);
  mjv_defaultOption(&impl_->option);
  mjr_defaultContext(&impl_->context);
  // sensors are not scenery: the rangefinder's ray would show in the images
  impl_->option.flags[mjVIS_RANGEFINDER] = 0;
  mjv_makeScene(model, &impl_->scene, 2000);
  const bool samples_differ =
      options.multisamples >= 0 && options.multisamples != model->vis.quality.offsamples;
  if (samples_differ || !options.shadows) {
    // the sample count is fixed when the off-screen buffer is made (no resize in 2.2.2)
    mjModel* copy = mj_copyModel(nullptr, model);
    if (samples_differ) copy->vis.quality.offsamples = options.multisamples;
    if (!options.shadows) copy->vis.quality.shadowsize = 0;
    mjr_makeContext(copy, &impl_->context, mjFONTSCALE_100);
    mj_deleteModel(copy);
  } else {
    mjr_makeContext(model, &impl_->context, mjFONTSCALE_100);
  }
  if (impl_->context.offWidth == 0) {
    mjv_freeScene(&impl_->scene);
    mjr_freeContext(&impl_->context);
    throw RenderError("mujoco could not create its off-screen framebuffer");
  }
  // with OSMesa the current buffer starts as the window buffer (platform.md)
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->context);
  impl_->scene.flags[mjRND_SHADOW] = options.shadows ? 1 : 0;
}

CameraRenderer::~CameraRenderer() {
  mjv_freeScene(&impl_->scene);
  mjr_freeContext(&impl_->context);
}

const mjModel* CameraRenderer::model() const {
  return impl_->model;
}

bool CameraRenderer::Rebind(const mjModel* model) {
  if (Structure(model) != impl_->structure) return false;
  impl_->model = model;
  return true;
}

void CameraRenderer::set_shadows(bool on) {
  if (on && impl_->context.shadowFBO == 0) {
    throw RenderError("this renderer was made without shadows: it has no shadow map");
  }
  options_.shadows = on;
  impl_->scene.flags[mjRND_SHADOW] = on ? 1 : 0;
}

namespace {

// Rows bottom-up to top-down, and the [0,1] depth buffer to metres along the optical axis.
CameraImage ConvertPixels(const mjModel* m, int width, int height,
                          const std::vector<unsigned char>& rgb, const std::vector<float>& depth) {
  CameraImage image;
  image.width = width;
  image.height = height;
  const double extent = m->stat.extent;
  const double znear = m->vis.map.znear * extent, zfar = m->vis.map.zfar * extent;
  image.rgb.resize(rgb.size());
  image.depth.resize(depth.size());
  for (int row = 0; row < height; ++row) {
    const int from = height - 1 - row;
    std::copy_n(rgb.begin() + from * width * 3, width * 3, image.rgb.begin() + row * width * 3);
    if (depth.empty()) continue;
    for (int col = 0; col < width; ++col) {
      const double d = depth[from * width + col];
      image.depth[row * width + col] =
          static_cast<float>(znear * zfar / (zfar - d * (zfar - znear)));
    }
  }
  return image;
}

// Removes from `scene` the geoms of the bodies `hidden` marks.
void HideBodies(const mjModel* m, const std::vector<bool>& hidden, mjvScene* scene) {
  int kept = 0;
  for (int i = 0; i < scene->ngeom; ++i) {
    const mjvGeom& geom = scene->geoms[i];
    const bool model_geom = geom.objtype == mjOBJ_GEOM && geom.objid >= 0 && geom.objid < m->ngeom;
    const int body = model_geom ? m->geom_bodyid[geom.objid] : -1;
    if (body >= 0 && body < static_cast<int>(hidden.size()) && hidden[body]) continue;
    scene->geoms[kept++] = geom;
  }
  scene->ngeom = kept;
}

// Moves the geoms of each body by its entry of `offsets`.
void OffsetBodies(const mjModel* m, const std::vector<std::array<double, 3>>& offsets,
                  mjvScene* scene) {
  for (int i = 0; i < scene->ngeom; ++i) {
    mjvGeom& geom = scene->geoms[i];
    if (geom.objtype != mjOBJ_GEOM || geom.objid < 0 || geom.objid >= m->ngeom) continue;
    const int body = m->geom_bodyid[geom.objid];
    if (body < 0 || body >= static_cast<int>(offsets.size())) continue;
    for (int k = 0; k < 3; ++k) geom.pos[k] += static_cast<float>(offsets[body][k]);
  }
}

// Narrows both of the scene's cameras to `window` of a width x height image: the near-plane
// rectangle of those pixels, so that the window's viewport shows them at the same scale.
// mujoco 2.2.2 sets a frustum's left and right from its centre and the viewport's aspect.
void NarrowFrustum(int width, int height, const PixelWindow& window, mjvScene* scene) {
  for (mjvGLCamera& camera : scene->camera) {
    const double pixel = (camera.frustum_top - camera.frustum_bottom) / height;
    const double top = camera.frustum_top - window.y * pixel;
    camera.frustum_center +=
        static_cast<float>((window.x + window.width / 2.0 - width / 2.0) * pixel);
    camera.frustum_top = static_cast<float>(top);
    camera.frustum_bottom = static_cast<float>(top - window.height * pixel);
  }
}

}  // namespace

CameraImage CameraRenderer::Render(mjData* data, int camera, int width, int height,
                                   const CameraPose* pose, const FrameOptions& frame) {
  if (width > impl_->context.offWidth || height > impl_->context.offHeight) {
    throw RenderError("image " + std::to_string(width) + "x" + std::to_string(height) +
                      " exceeds the off-screen buffer " + std::to_string(impl_->context.offWidth) +
                      "x" + std::to_string(impl_->context.offHeight) +
                      " (raise <visual><global offwidth offheight>)");
  }
  const PixelWindow full{0, 0, width, height};
  const PixelWindow window = frame.window.value_or(full);
  if (window.width <= 0 || window.height <= 0 || window.x < 0 || window.y < 0 ||
      window.x + window.width > width || window.y + window.height > height) {
    throw RenderError("window " + std::to_string(window.width) + "x" +
                      std::to_string(window.height) + " at (" + std::to_string(window.x) + ", " +
                      std::to_string(window.y) + ") is not inside the " + std::to_string(width) +
                      "x" + std::to_string(height) + " image");
  }
  const mjModel* m = impl_->model;
  impl_->camera.type = mjCAMERA_FIXED;
  impl_->camera.fixedcamid = camera;
  // a pose override: the scene reads the camera from mjData; put it back afterwards
  CameraPose saved;
  if (pose != nullptr) {
    saved = CameraPoseOf(data, camera);
    std::copy_n(pose->position.begin(), 3, data->cam_xpos + 3 * camera);
    std::copy_n(pose->xmat.begin(), 9, data->cam_xmat + 9 * camera);
  }
  mjv_updateScene(m, data, &impl_->option, nullptr, &impl_->camera, mjCAT_ALL, &impl_->scene);
  if (pose != nullptr) {
    std::copy_n(saved.position.begin(), 3, data->cam_xpos + 3 * camera);
    std::copy_n(saved.xmat.begin(), 9, data->cam_xmat + 9 * camera);
  }
  if (!frame.hidden_bodies.empty()) HideBodies(m, frame.hidden_bodies, &impl_->scene);
  if (!frame.body_offsets.empty()) OffsetBodies(m, frame.body_offsets, &impl_->scene);
  if (window != full) NarrowFrustum(width, height, window, &impl_->scene);
  mjrRect viewport{0, 0, window.width, window.height};
  // several renderers share a thread's GL context (one per scene): bind this one's buffer
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->context);
  mjr_render(viewport, &impl_->scene, &impl_->context);

  const int pixels = window.width * window.height;
  std::vector<unsigned char> rgb(pixels * 3);
  std::vector<float> depth(frame.depth ? pixels : 0);
  mjr_readPixels(rgb.data(), frame.depth ? depth.data() : nullptr, viewport, &impl_->context);
  return ConvertPixels(m, window.width, window.height, rgb, depth);
}

}  // namespace mend::render
