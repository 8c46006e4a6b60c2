// An off-screen OpenGL context, current on the thread that made it: OSMesa (default) or EGL
// surfaceless, picked at build time with -DMEND_GL_BACKEND (platform.md, "Off-screen
// rendering that works").
#ifndef MEND_RENDER_GL_CONTEXT_H_
#define MEND_RENDER_GL_CONTEXT_H_

#include <memory>
#include <stdexcept>
#include <string>

namespace mend::render {

// Off-screen GL could not be set up (no driver, no display device, ...).
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The backend this build was compiled for: "OSMesa" or "EGL".
const char* CompiledGlBackend();

// Owns the context; not copyable, not movable across threads. Make one per worker thread
// and reuse it (creating a context and mjr_makeContext cost about 0.1 s together).
class GlContext {
 public:
  // Creates the context and makes it current. Throws RenderError with the reason.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // The GL_RENDERER string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string renderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Makes sure a GL context is current on the calling thread: keeps the one that is, or
// creates this thread's own (kept until the thread ends) and makes it current. Throws
// RenderError. Renderers made afterwards must be used on this thread only.
void EnsureThreadGlContext();

}  // namespace mend::render

#endif  // MEND_RENDER_GL_CONTEXT_H_
