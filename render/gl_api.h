// Every OpenGL function dtf_render (and Dear ImGui's OpenGL3 backend) calls, as function pointers
// loaded from the current context's own getProcAddress. Why not link libGL/libOpenGL: libOSMesa
// exports the gl* symbols itself, as does glvnd's libOpenGL, and which one a direct call reaches
// depends on link order; loading through the active context always reaches its driver.
// Call as gl::Clear(GL_COLOR_BUFFER_BIT) after a GlContext::makeCurrent().
#pragma once
#include <GL/glcorearb.h>

// X(type, name): name is the GL function without its "gl" prefix.
#define DTF_GL_FUNCTIONS(X)                                  \
  X(PFNGLGETERRORPROC, GetError)                             \
  X(PFNGLGETSTRINGPROC, GetString)                           \
  X(PFNGLGETSTRINGIPROC, GetStringi)                         \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                       \
  X(PFNGLISENABLEDPROC, IsEnabled)                           \
  X(PFNGLENABLEPROC, Enable)                                 \
  X(PFNGLDISABLEPROC, Disable)                               \
  X(PFNGLVIEWPORTPROC, Viewport)                             \
  X(PFNGLSCISSORPROC, Scissor)                               \
  X(PFNGLCLEARPROC, Clear)                                   \
  X(PFNGLCLEARCOLORPROC, ClearColor)                         \
  X(PFNGLCLEARBUFFERFVPROC, ClearBufferfv)                   \
  X(PFNGLCLEARBUFFERIVPROC, ClearBufferiv)                   \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                           \
  X(PFNGLDEPTHMASKPROC, DepthMask)                           \
  X(PFNGLPOLYGONMODEPROC, PolygonMode)                       \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                   \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                           \
  X(PFNGLBLENDEQUATIONPROC, BlendEquation)                   \
  X(PFNGLBLENDEQUATIONSEPARATEPROC, BlendEquationSeparate)   \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)           \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                       \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                         \
  X(PFNGLREADPIXELSPROC, ReadPixels)                         \
  X(PFNGLDRAWBUFFERSPROC, DrawBuffers)                       \
  X(PFNGLFINISHPROC, Finish)                                 \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)               \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)         \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)               \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer) \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus) \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)               \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)             \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)       \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)             \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)       \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                   \
  X(PFNGLGENTEXTURESPROC, GenTextures)                       \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                 \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                       \
  X(PFNGLBINDSAMPLERPROC, BindSampler)                       \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                         \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                   \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                         \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                   \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                         \
  X(PFNGLBUFFERDATAPROC, BufferData)                         \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                   \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)               \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)         \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)               \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)   \
  X(PFNGLDISABLEVERTEXATTRIBARRAYPROC, DisableVertexAttribArray) \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)       \
  X(PFNGLVERTEXATTRIB3FPROC, VertexAttrib3f)                 \
  X(PFNGLGETATTRIBLOCATIONPROC, GetAttribLocation)           \
  X(PFNGLCREATESHADERPROC, CreateShader)                     \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                     \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                   \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                       \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)             \
  X(PFNGLDELETESHADERPROC, DeleteShader)                     \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                   \
  X(PFNGLATTACHSHADERPROC, AttachShader)                     \
  X(PFNGLDETACHSHADERPROC, DetachShader)                     \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                       \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                     \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)           \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                   \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                         \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)         \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                           \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                           \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                           \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                           \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)             \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)             \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                         \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                     \
  X(PFNGLDRAWELEMENTSBASEVERTEXPROC, DrawElementsBaseVertex)

namespace dtf::render {

namespace gl {
#define DTF_GL_DECLARE(type, name) extern type name;
DTF_GL_FUNCTIONS(DTF_GL_DECLARE)
#undef DTF_GL_DECLARE
}  // namespace gl

using GlProc = void (*)();
using GlGetProcAddress = GlProc (*)(const char* name);

// Loads every function of DTF_GL_FUNCTIONS through getProc. `owner` identifies the context: the
// table is reloaded only when it changes. Throws std::runtime_error naming a missing function.
void loadGlFunctions(GlGetProcAddress getProc, const void* owner);
// Called by a context's destructor so a later context at the same address reloads the table.
void forgetGlFunctions(const void* owner);

// Throws std::runtime_error("<where>: GL error 0x...") when glGetError reports one.
void checkGlError(const char* where);

}  // namespace dtf::render
