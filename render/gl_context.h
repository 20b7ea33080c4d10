// An OpenGL 4.x core context: offscreen (EGL surfaceless on Mesa, OSMesa as fallback) or a GLFW
// window (glfw_window.h). Drawing code is the same for all: it renders into its own framebuffer
// (render_targets.h) through the function table of gl_api.h, which makeCurrent() loads.
#pragma once
#include <memory>
#include <stdexcept>
#include <string>

namespace dtf::render {

enum class GlBackend { EglSurfaceless, OsMesa, GlfwWindow };
const char* backendName(GlBackend backend);  // "egl", "osmesa", "glfw"

// Thrown when no context of the requested kind can be made (no driver, no display).
class GlUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread and points gl:: at its functions.
  virtual void makeCurrent() = 0;
  virtual GlBackend backend() const = 0;
  // e.g. "egl: 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)"; needs current.
  std::string description() const;

 protected:
  GlContext() = default;
};

// The offscreen context: DTF_GL=egl or DTF_GL=osmesa forces one; otherwise EGL surfaceless first,
// then OSMesa. Throws GlUnavailable listing why each failed. Returns it current.
std::unique_ptr<GlContext> createOffscreenContext();
std::unique_ptr<GlContext> createEglSurfacelessContext();
std::unique_ptr<GlContext> createOsMesaContext();

}  // namespace dtf::render
