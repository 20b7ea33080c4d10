#include "render/gl_context.h"

#include <cstdlib>

#include "render/gl_api.h"

namespace dtf::render {

const char* backendName(GlBackend backend) {
  switch (backend) {
    case GlBackend::EglSurfaceless: return "egl";
    case GlBackend::OsMesa: return "osmesa";
    case GlBackend::GlfwWindow: return "glfw";
  }
  return "?";
}

std::string GlContext::description() const {
  auto text = [](GLenum name) {
    const GLubyte* s = gl::GetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return std::string(backendName(backend())) + ": " + text(GL_VERSION) + ", " + text(GL_RENDERER);
}

std::unique_ptr<GlContext> createOffscreenContext() {
  const char* forced = std::getenv("DTF_GL");
  std::string choice = forced ? forced : "";
  if (choice == "egl") return createEglSurfacelessContext();
  if (choice == "osmesa") return createOsMesaContext();
  if (!choice.empty()) throw GlUnavailable("DTF_GL='" + choice + "': expected 'egl' or 'osmesa'");
  std::string reasons;
  try {
    return createEglSurfacelessContext();
  } catch (const GlUnavailable& e) {
    reasons = e.what();
  }
  try {
    return createOsMesaContext();
  } catch (const GlUnavailable& e) {
    throw GlUnavailable("no offscreen OpenGL context: " + reasons + "; " + e.what());
  }
}

}  // namespace dtf::render
