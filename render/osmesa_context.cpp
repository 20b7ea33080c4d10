// OSMesa (Mesa's software off-screen API), loaded with dlopen so that dtf_render neither links it
// (its exported gl* symbols would clash with glvnd's) nor needs it installed when EGL works.
#include <dlfcn.h>

#include <vector>

#include "render/gl_api.h"
#include "render/gl_context.h"

namespace dtf::render {
namespace {

// The few declarations of <GL/osmesa.h> used here (that header drags in <GL/gl.h>).
using OSMesaContext = struct osmesa_context*;
constexpr int kOsMesaFormat = 0x22, kOsMesaRgba = 0x1908, kOsMesaDepthBits = 0x30,
              kOsMesaProfile = 0x33, kOsMesaCoreProfile = 0x34, kOsMesaMajor = 0x36,
              kOsMesaMinor = 0x37;
using CreateContextAttribsFn = OSMesaContext (*)(const int* attribs, OSMesaContext share);
using DestroyContextFn = void (*)(OSMesaContext);
using MakeCurrentFn = unsigned char (*)(OSMesaContext, void* buffer, unsigned type, int w, int h);
using GetProcAddressFn = GlProc (*)(const char* name);

GetProcAddressFn osMesaGetProcAddress = nullptr;
GlProc osMesaProc(const char* name) { return osMesaGetProcAddress(name); }

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    library_ = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!library_) throw GlUnavailable(std::string("OSMesa: ") + dlerror());
    auto create = reinterpret_cast<CreateContextAttribsFn>(dlsym(library_, "OSMesaCreateContextAttribs"));
    destroy_ = reinterpret_cast<DestroyContextFn>(dlsym(library_, "OSMesaDestroyContext"));
    makeCurrent_ = reinterpret_cast<MakeCurrentFn>(dlsym(library_, "OSMesaMakeCurrent"));
    osMesaGetProcAddress = reinterpret_cast<GetProcAddressFn>(dlsym(library_, "OSMesaGetProcAddress"));
    if (!create || !destroy_ || !makeCurrent_ || !osMesaGetProcAddress) {
      dlclose(library_);
      throw GlUnavailable("OSMesa: libOSMesa.so.8 lacks the context functions");
    }
    for (int version : {45, 43, 41, 33}) {
      const int attribs[] = {kOsMesaFormat, kOsMesaRgba, kOsMesaDepthBits, 24, kOsMesaProfile,
                             kOsMesaCoreProfile, kOsMesaMajor, version / 10, kOsMesaMinor,
                             version % 10, 0};
      context_ = create(attribs, nullptr);
      if (context_) break;
    }
    if (!context_) {
      dlclose(library_);
      throw GlUnavailable("OSMesa: no OpenGL 3.3+ core context");
    }
    makeCurrent();
  }

  ~OsMesaContext() override {
    forgetGlFunctions(this);
    destroy_(context_);
    // libOSMesa stays loaded: its function pointers may still sit in gl:: and in static state.
  }

  void makeCurrent() override {
    // OSMesa needs a client buffer to bind; drawing goes to framebuffer objects, so a tiny one.
    if (!makeCurrent_(context_, buffer_.data(), GL_UNSIGNED_BYTE, kBufferSide, kBufferSide))
      throw GlUnavailable("OSMesa: OSMesaMakeCurrent failed");
    loadGlFunctions(osMesaProc, this);
  }

  GlBackend backend() const override { return GlBackend::OsMesa; }

 private:
  static constexpr int kBufferSide = 4;
  void* library_ = nullptr;
  OSMesaContext context_ = nullptr;
  DestroyContextFn destroy_ = nullptr;
  MakeCurrentFn makeCurrent_ = nullptr;
  std::vector<unsigned char> buffer_ = std::vector<unsigned char>(kBufferSide * kBufferSide * 4);
};

}  // namespace

std::unique_ptr<GlContext> createOsMesaContext() { return std::make_unique<OsMesaContext>(); }

}  // namespace dtf::render
