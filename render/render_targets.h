// The framebuffer every drawing goes to, with one colour attachment per output of the shaders
// (one pass fills all: llvmpipe rasterises on the CPU, so each extra pass costs a full frame):
//   0 colour RGBA8, 1 camera z in metres (R32F, 0 = nothing), 2 object id (R32I, -1 = none),
//   3 per-vertex attribute (RGBA32F, xyz used), plus a 32-bit float depth buffer.
#pragma once

namespace dtf::render {

enum RenderTarget : int { kColorTarget = 0, kCameraZTarget = 1, kIdTarget = 2, kAttributeTarget = 3 };

class RenderTargets {
 public:
  RenderTargets(int width, int height);  // needs a current context
  ~RenderTargets();
  RenderTargets(const RenderTargets&) = delete;
  RenderTargets& operator=(const RenderTargets&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  // Binds for drawing into all four targets (or only colour, for overlays such as ImGui whose
  // shaders write one output).
  void bindAll();
  void bindColorOnly();
  // Reads one target, rows bottom-up as GL stores them, into `pixels`.
  void read(RenderTarget target, unsigned format, unsigned type, void* pixels);
  // Reads the w x h rectangle whose lower-left pixel is (x, y) in GL's bottom-up rows.
  void read(RenderTarget target, int x, int y, int w, int h, unsigned format, unsigned type, void* pixels);
  unsigned framebuffer() const { return framebuffer_; }

 private:
  int width_, height_;
  unsigned framebuffer_ = 0;
  unsigned renderbuffers_[5] = {};
};

}  // namespace dtf::render
