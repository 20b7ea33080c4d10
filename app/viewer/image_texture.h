// A GL texture holding one BGR picture for ImGui::Image (the OpenGL3 backend takes the texture
// name as ImTextureID). Calls go through render/gl_api.h; needs the GL context current.
#pragma once
#include <opencv2/core.hpp>

namespace dtf::viewer {

class ImageTexture {
 public:
  ImageTexture() = default;
  ~ImageTexture();
  ImageTexture(const ImageTexture&) = delete;
  ImageTexture& operator=(const ImageTexture&) = delete;

  void upload(const cv::Mat& bgr);  // CV_8UC3
  void* imguiId() const { return reinterpret_cast<void*>(static_cast<intptr_t>(texture_)); }
  bool empty() const { return texture_ == 0; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  unsigned texture_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace dtf::viewer
