#include "render/render_targets.h"

#include <stdexcept>
#include <string>

#include "render/gl_api.h"

namespace dtf::render {

RenderTargets::RenderTargets(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("RenderTargets: bad size " + std::to_string(width) + "x" + std::to_string(height));
  const GLenum formats[5] = {GL_RGBA8, GL_R32F, GL_R32I, GL_RGBA32F, GL_DEPTH_COMPONENT32F};
  gl::GenFramebuffers(1, &framebuffer_);
  gl::BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  gl::GenRenderbuffers(5, renderbuffers_);
  for (int i = 0; i < 5; ++i) {
    gl::BindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[i]);
    gl::RenderbufferStorage(GL_RENDERBUFFER, formats[i], width, height);
    GLenum attachment = i < 4 ? GL_COLOR_ATTACHMENT0 + i : GL_DEPTH_ATTACHMENT;
    gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, renderbuffers_[i]);
  }
  GLenum status = gl::CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("RenderTargets: framebuffer incomplete (" + std::to_string(status) + ")");
  bindAll();
  checkGlError("RenderTargets");
}

RenderTargets::~RenderTargets() {
  gl::DeleteRenderbuffers(5, renderbuffers_);
  gl::DeleteFramebuffers(1, &framebuffer_);
}

void RenderTargets::bindAll() {
  gl::BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  const GLenum buffers[4] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
                             GL_COLOR_ATTACHMENT3};
  gl::DrawBuffers(4, buffers);
  gl::Viewport(0, 0, width_, height_);
}

void RenderTargets::bindColorOnly() {
  gl::BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  const GLenum buffers[4] = {GL_COLOR_ATTACHMENT0, GL_NONE, GL_NONE, GL_NONE};
  gl::DrawBuffers(4, buffers);
  gl::Viewport(0, 0, width_, height_);
}

void RenderTargets::read(RenderTarget target, unsigned format, unsigned type, void* pixels) {
  read(target, 0, 0, width_, height_, format, type, pixels);
}

void RenderTargets::read(RenderTarget target, int x, int y, int w, int h, unsigned format, unsigned type, void* pixels) {
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  gl::ReadBuffer(GL_COLOR_ATTACHMENT0 + target);
  gl::PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl::ReadPixels(x, y, w, h, format, type, pixels);
  checkGlError("RenderTargets::read");
}

}  // namespace dtf::render
