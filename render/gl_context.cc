#include "render/gl_context.h"

#include <GL/gl.h>

#include <cstdlib>
#include <mutex>
#include <opencv2/core/utility.hpp>
#include <vector>

#if defined(MEND_GL_OSMESA)
#include <GL/osmesa.h>
#elif defined(MEND_GL_EGL)
#include <EGL/egl.h>
#include <EGL/eglext.h>
#else
#error "define MEND_GL_OSMESA or MEND_GL_EGL (CMake option MEND_GL_BACKEND)"
#endif

namespace mend::render {

namespace {

// No llvmpipe rasterizer thread, unless the user chose otherwise: each context rasterizes in
// the thread that draws, and the campaign's worker threads are the parallelism. llvmpipe's own
// threads (as many as cores) oversubscribe the machine, and are the process's, not a
// context's: with LP_NUM_THREADS=1 every worker's images queued for one shared rasterizer
// thread (perf sched: one llvmpipe-0 thread, 0.8 s of a 40-trial run). Measured on 2 cores
// (bench/campaign, 40 trials): --jobs 2 gave 1.48x the throughput of --jobs 1 with llvmpipe's
// threads, 1.70x with one, 1.78x with none. The images are the same bytes either way.
// OpenCV likewise runs in the calling thread only: its parallel_for_ treats a call made while
// another thread is inside one as nested and runs it whole, so with several workers how an
// image is split into stripes (connected components, for one, are labelled per stripe and then
// merged) would depend on timing and on the machine's core count, and so might LOCATE's answer.
// Once per process, before the first context (every thread makes one before its first image):
// the other threads wait here for it.
void RasterizeInTheDrawingThread() {
  static std::once_flag once;
  std::call_once(once, [] {
    setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    cv::setNumThreads(1);
  });
}

}  // namespace

#if defined(MEND_GL_OSMESA)

const char* CompiledGlBackend() {
  return "OSMesa";
}

struct GlContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  // the default framebuffer; mujoco renders off-screen
};

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  RasterizeInTheDrawingThread();
  impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (impl_->context == nullptr) throw RenderError("OSMesa: cannot create a GL context");
  constexpr int kSize = 16;
  impl_->buffer.resize(kSize * kSize * 4);
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, kSize, kSize)) {
    OSMesaDestroyContext(impl_->context);
    throw RenderError("OSMesa: cannot make the GL context current");
  }
}

GlContext::~GlContext() {
  OSMesaDestroyContext(impl_->context);
}

#elif defined(MEND_GL_EGL)

const char* CompiledGlBackend() {
  return "EGL";
}

struct GlContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

namespace {

std::string EglError(const char* what) {
  return std::string("EGL: ") + what + " (error 0x" + [] {
    char hex[16];
    std::snprintf(hex, sizeof hex, "%x", eglGetError());
    return std::string(hex);
  }() + ")";
}

}  // namespace

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  RasterizeInTheDrawingThread();
  // a plain eglGetDisplay fails without a display (0x3001): ask for Mesa's surfaceless one
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) throw RenderError("EGL: no eglGetPlatformDisplayEXT");
  impl_->display =
      get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (impl_->display == EGL_NO_DISPLAY) throw RenderError(EglError("no surfaceless display"));
  if (!eglInitialize(impl_->display, nullptr, nullptr))
    throw RenderError(EglError("eglInitialize"));
  const EGLint attributes[] = {EGL_SURFACE_TYPE,
                               EGL_PBUFFER_BIT,
                               EGL_RENDERABLE_TYPE,
                               EGL_OPENGL_BIT,
                               EGL_RED_SIZE,
                               8,
                               EGL_GREEN_SIZE,
                               8,
                               EGL_BLUE_SIZE,
                               8,
                               EGL_ALPHA_SIZE,
                               8,
                               EGL_DEPTH_SIZE,
                               24,
                               EGL_STENCIL_SIZE,
                               8,
                               EGL_NONE};
  EGLConfig config;
  EGLint count = 0;
  if (!eglChooseConfig(impl_->display, attributes, &config, 1, &count) || count < 1) {
    eglTerminate(impl_->display);
    throw RenderError(EglError("no RGBA8/depth24 OpenGL config"));
  }
  eglBindAPI(EGL_OPENGL_API);
  impl_->context = eglCreateContext(impl_->display, config, EGL_NO_CONTEXT, nullptr);
  if (impl_->context == EGL_NO_CONTEXT ||
      !eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context)) {
    eglTerminate(impl_->display);
    throw RenderError(EglError("cannot create or make current a surfaceless context"));
  }
}

GlContext::~GlContext() {
  eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(impl_->display, impl_->context);
  eglTerminate(impl_->display);
}

#endif

namespace {

bool AnyContextCurrent() {
#if defined(MEND_GL_OSMESA)
  return OSMesaGetCurrentContext() != nullptr;
#else
  return eglGetCurrentContext() != EGL_NO_CONTEXT;
#endif
}

}  // namespace

void EnsureThreadGlContext() {
  thread_local std::unique_ptr<GlContext> own;
  if (AnyContextCurrent()) return;
  own = std::make_unique<GlContext>();
}

std::string GlContext::renderer() const {
  const GLubyte* name = glGetString(GL_RENDERER);
  return name ? reinterpret_cast<const char*>(name) : "unknown";
}

}  // namespace mend::render
