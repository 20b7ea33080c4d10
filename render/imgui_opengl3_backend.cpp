// Compiles Dear ImGui's OpenGL3 renderer backend (Debian ships it as a source file) against the
// function table of gl_api.h. Its own loader (imgui_impl_opengl3_loader.h, a stripped gl3w)
// dlopens libGL.so.1 and asks glXGetProcAddressARB: that reaches glvnd's dispatch, which an OSMesa
// context does not use, and a display-less box may lack libGL entirely. With
// IMGUI_IMPL_OPENGL_LOADER_CUSTOM the backend calls plain glXxx names, which we alias here to
// gl::Xxx, so it draws under EGL, OSMesa and GLFW alike, through whichever context is current.
#include "render/gl_api.h"

#define DTF_GL_ALIAS(type, name) [[maybe_unused]] static type& gl##name = ::dtf::render::gl::name;
DTF_GL_FUNCTIONS(DTF_GL_ALIAS)
#undef DTF_GL_ALIAS

#define IMGUI_IMPL_OPENGL_LOADER_CUSTOM
#include "imgui_impl_opengl3.cpp"
