// EGL surfaceless (Mesa's EGL_PLATFORM_SURFACELESS_MESA): no display server, no pbuffer; all
// drawing goes to framebuffer objects.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "render/gl_api.h"
#include "render/gl_context.h"

namespace dtf::render {
namespace {

std::string eglErrorText(const char* what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", eglGetError());
  return std::string("EGL: ") + what + " failed (" + code + ")";
}

GlProc eglProc(const char* name) { return reinterpret_cast<GlProc>(eglGetProcAddress(name)); }

class EglContext final : public GlContext {
 public:
  EglContext() {
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) throw GlUnavailable("EGL: eglGetPlatformDisplayEXT is missing");
    display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) throw GlUnavailable(eglErrorText("surfaceless display"));
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) throw GlUnavailable(eglErrorText("eglInitialize"));
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(OpenGL)");

    // EGL_SURFACE_TYPE defaults to EGL_WINDOW_BIT, which no surfaceless config has.
    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display_, configAttribs, &config, 1, &count) || count == 0)
      fail("eglChooseConfig");
    // Newest first; llvmpipe gives 4.5. The shaders need only 3.3.
    for (EGLint version : {45, 43, 41, 33}) {
      const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, version / 10,
                                       EGL_CONTEXT_MINOR_VERSION, version % 10,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
      context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, contextAttribs);
      if (context_ != EGL_NO_CONTEXT) break;
    }
    if (context_ == EGL_NO_CONTEXT) fail("eglCreateContext (OpenGL 3.3+ core)");
    makeCurrent();
  }

  ~EglContext() override {
    forgetGlFunctions(this);
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    // The display is not terminated: EGL displays are shared per process, and terminating one
    // would pull it from under another context (the tests make several).
  }

  void makeCurrent() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw GlUnavailable(eglErrorText("eglMakeCurrent (surfaceless)"));
    loadGlFunctions(eglProc, this);
  }

  GlBackend backend() const override { return GlBackend::EglSurfaceless; }

 private:
  [[noreturn]] void fail(const char* what) {
    std::string text = eglErrorText(what);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    throw GlUnavailable(text);
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> createEglSurfacelessContext() { return std::make_unique<EglContext>(); }

}  // namespace dtf::render
