#include "app/viewer/image_texture.h"

#include <opencv2/imgproc.hpp>

#include "render/gl_api.h"

namespace dtf::viewer {
using namespace render;

ImageTexture::~ImageTexture() {
  if (texture_) gl::DeleteTextures(1, &texture_);
}

void ImageTexture::upload(const cv::Mat& bgr) {
  cv::Mat rgba;
  cv::cvtColor(bgr, rgba, cv::COLOR_BGR2RGBA);
  if (!texture_) gl::GenTextures(1, &texture_);
  gl::BindTexture(GL_TEXTURE_2D, texture_);
  gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl::PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl::TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, rgba.cols, rgba.rows, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
  gl::BindTexture(GL_TEXTURE_2D, 0);
  width_ = rgba.cols;
  height_ = rgba.rows;
}

}  // namespace dtf::viewer
