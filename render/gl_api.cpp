#include "render/gl_api.h"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace dtf::render {

namespace gl {
#define DTF_GL_DEFINE(type, name) type name = nullptr;
DTF_GL_FUNCTIONS(DTF_GL_DEFINE)
#undef DTF_GL_DEFINE
}  // namespace gl

namespace {
const void* loadedOwner = nullptr;
}

void loadGlFunctions(GlGetProcAddress getProc, const void* owner) {
  if (owner != nullptr && owner == loadedOwner) return;
#define DTF_GL_LOAD(type, name)                                                          \
  gl::name = reinterpret_cast<type>(getProc("gl" #name));                                \
  if (!gl::name) throw std::runtime_error("OpenGL function gl" #name " is not available");
  DTF_GL_FUNCTIONS(DTF_GL_LOAD)
#undef DTF_GL_LOAD
  loadedOwner = owner;
}

void forgetGlFunctions(const void* owner) {
  if (owner == loadedOwner) loadedOwner = nullptr;
}

void checkGlError(const char* where) {
  GLenum error = gl::GetError();
  if (error == GL_NO_ERROR) return;
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", error);
  throw std::runtime_error(std::string(where) + ": GL error " + code);
}

}  // namespace dtf::render
