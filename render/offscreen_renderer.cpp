#include "render/offscreen_renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

#include "render/box_edges.h"
#include "render/gl_api.h"
#include "render/pinhole_projection.h"

namespace dtf::render {
namespace {

void setColorOverride(ShaderProgram& program, const std::optional<Eigen::Vector3f>& color) {
  program.set("useUniformColor", color ? 1 : 0);
  program.set("uniformColor", color.value_or(Eigen::Vector3f::Zero()));
}

}  // namespace

OffscreenRenderer::OffscreenRenderer(int width, int height)
    : targets_(std::make_unique<RenderTargets>(width, height)),
      meshProgram_("mesh.vert.glsl", "mesh.frag.glsl"),
      pointsProgram_("points.vert.glsl", "flat.frag.glsl"),
      linesProgram_("lines.vert.glsl", "flat.frag.glsl", "lines.geom.glsl"),
      unitBox_(boxEdges(Eigen::Vector3f::Ones())) {
  CameraIntrinsics camera;
  camera.width = width;
  camera.height = height;
  camera.cx = (width - 1) / 2.0;
  camera.cy = (height - 1) / 2.0;
  camera.fx = camera.fy = 0.9 * width;
  setCamera(camera);
}

void OffscreenRenderer::resize(int width, int height) {
  if (width == targets_->width() && height == targets_->height()) return;
  targets_.reset();
  targets_ = std::make_unique<RenderTargets>(width, height);
}

void OffscreenRenderer::setCamera(const CameraIntrinsics& camera, float nearMetres, float farMetres) {
  projection_ = pinholeProjection(camera, nearMetres, farMetres);
}

void OffscreenRenderer::clear() {
  targets_->bindAll();
  gl::DepthMask(GL_TRUE);
  gl::Disable(GL_SCISSOR_TEST);
  GLfloat color[4] = {background_.x(), background_.y(), background_.z(), 1.f};
  if (transparentBackground_) color[0] = color[1] = color[2] = color[3] = 0.f;
  const GLfloat zero[4] = {0.f, 0.f, 0.f, 0.f};
  const GLint noId[4] = {-1, 0, 0, 0};
  const GLfloat farDepth = 1.f;
  gl::ClearBufferfv(GL_COLOR, kColorTarget, color);
  gl::ClearBufferfv(GL_COLOR, kCameraZTarget, zero);
  gl::ClearBufferiv(GL_COLOR, kIdTarget, noId);
  gl::ClearBufferfv(GL_COLOR, kAttributeTarget, zero);
  gl::ClearBufferfv(GL_DEPTH, 0, &farDepth);
}

void OffscreenRenderer::beginDraw() {
  targets_->bindAll();
  gl::Enable(GL_DEPTH_TEST);
  gl::DepthFunc(GL_LESS);
  gl::DepthMask(GL_TRUE);
  gl::Disable(GL_BLEND);
  gl::Disable(GL_CULL_FACE);
  gl::Disable(GL_SCISSOR_TEST);
  gl::Enable(GL_PROGRAM_POINT_SIZE);
  gl::PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

void OffscreenRenderer::drawMesh(GpuMesh& mesh, const Eigen::Matrix4f& modelToCamera, int id,
                                 const MeshStyle& style) {
  if (mesh.triangleCount() == 0) return;
  beginDraw();
  meshProgram_.use();
  meshProgram_.set("modelToCamera", modelToCamera);
  Eigen::Matrix3f normalToCamera = modelToCamera.topLeftCorner<3, 3>().inverse().transpose();
  meshProgram_.set("normalToCamera", normalToCamera);
  meshProgram_.set("projection", projection_);
  meshProgram_.set("objectId", id);
  meshProgram_.set("lit", style.lit ? 1 : 0);
  setColorOverride(meshProgram_, style.color);
  mesh.bindForDraw();
  gl::DrawElements(GL_TRIANGLES, 3 * mesh.triangleCount(), GL_UNSIGNED_INT, nullptr);
  gl::BindVertexArray(0);
}

void OffscreenRenderer::drawPoints(GpuPointCloud& cloud, const Eigen::Matrix4f& modelToCamera, float pointSizePx,
                                   int id, const std::optional<Eigen::Vector3f>& color) {
  if (cloud.size() == 0) return;
  beginDraw();
  pointsProgram_.use();
  pointsProgram_.set("modelToCamera", modelToCamera);
  pointsProgram_.set("projection", projection_);
  pointsProgram_.set("pointSize", pointSizePx * pixelScale_);
  pointsProgram_.set("objectId", id);
  pointsProgram_.set("roundPoints", pointSizePx > 2.5f ? 1 : 0);  // small sprites stay square (at 1x)
  setColorOverride(pointsProgram_, color);
  cloud.bindForDraw();
  gl::DrawArrays(GL_POINTS, 0, cloud.size());
  gl::BindVertexArray(0);
}

void OffscreenRenderer::drawLines(GpuLines& lines, const Eigen::Matrix4f& modelToCamera, float widthPx, int id,
                                  const std::optional<Eigen::Vector3f>& color) {
  if (lines.segmentCount() == 0) return;
  beginDraw();
  linesProgram_.use();
  linesProgram_.set("modelToCamera", modelToCamera);
  linesProgram_.set("projection", projection_);
  linesProgram_.set("viewportSize", Eigen::Vector2f(targets_->width(), targets_->height()));
  linesProgram_.set("lineWidth", widthPx * pixelScale_);
  linesProgram_.set("objectId", id);
  linesProgram_.set("roundPoints", 0);
  setColorOverride(linesProgram_, color);
  lines.bindForDraw();
  gl::DrawArrays(GL_LINES, 0, 2 * lines.segmentCount());
  gl::BindVertexArray(0);
}

void OffscreenRenderer::drawBoxLines(const Eigen::Matrix4f& boxToCamera, const Eigen::Vector3f& size,
                                     const Eigen::Vector3f& color, float widthPx, int id) {
  Eigen::Matrix4f scaled = boxToCamera * Eigen::Affine3f(Eigen::Scaling(size)).matrix();
  drawLines(unitBox_, scaled, widthPx, id, color);
}

cv::Mat OffscreenRenderer::readColor() {
  cv::Mat image(targets_->height(), targets_->width(), CV_8UC3);
  targets_->read(kColorTarget, GL_BGR, GL_UNSIGNED_BYTE, image.data);
  cv::flip(image, image, 0);  // GL's row 0 is the bottom
  return image;
}

cv::Mat OffscreenRenderer::readColorAlpha() {
  cv::Mat image(targets_->height(), targets_->width(), CV_8UC4);
  targets_->read(kColorTarget, GL_BGRA, GL_UNSIGNED_BYTE, image.data);
  cv::flip(image, image, 0);
  return image;
}

cv::Mat OffscreenRenderer::readDepthMetres() {
  cv::Mat image(targets_->height(), targets_->width(), CV_32F);
  targets_->read(kCameraZTarget, GL_RED, GL_FLOAT, image.data);
  cv::flip(image, image, 0);
  return image;
}

cv::Mat OffscreenRenderer::readIds() {
  cv::Mat image(targets_->height(), targets_->width(), CV_32S);
  targets_->read(kIdTarget, GL_RED_INTEGER, GL_INT, image.data);
  cv::flip(image, image, 0);
  return image;
}

int OffscreenRenderer::readIdAt(int x, int y) {
  if (x < 0 || y < 0 || x >= width() || y >= height()) return -1;
  int id = -1;
  targets_->read(kIdTarget, x, height() - 1 - y, 1, 1, GL_RED_INTEGER, GL_INT, &id);
  return id;
}

cv::Mat OffscreenRenderer::readAttribute() {
  cv::Mat image(targets_->height(), targets_->width(), CV_32FC3);
  targets_->read(kAttributeTarget, GL_RGB, GL_FLOAT, image.data);
  cv::flip(image, image, 0);
  return image;
}

void OffscreenRenderer::blitColorTo(unsigned framebuffer, int width, int height) {
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, targets_->framebuffer());
  gl::ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  gl::BlitFramebuffer(0, 0, targets_->width(), targets_->height(), 0, 0, width, height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  gl::BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  gl::Viewport(0, 0, width, height);
}

void OffscreenRenderer::downsampleColorInto(OffscreenRenderer& target, OffscreenRenderer* scratch) {
  const int factor = width() / std::max(target.width(), 1);
  if ((factor != 2 && factor != 4) || target.width() * factor != width() || target.height() * factor != height())
    throw std::invalid_argument("downsampleColorInto: " + std::to_string(width()) + "x" + std::to_string(height()) +
                                " is not 2 or 4 times " + std::to_string(target.width()) + "x" +
                                std::to_string(target.height()));
  if (factor == 4) {
    if (!scratch) throw std::invalid_argument("downsampleColorInto: 4:1 needs a scratch renderer");
    scratch->resize(width() / 2, height() / 2);
    downsampleColorInto(*scratch);
    scratch->downsampleColorInto(target);
    return;
  }
  target.bindColorOnly();  // draws into the colour attachment only
  gl::BindFramebuffer(GL_READ_FRAMEBUFFER, targets_->framebuffer());
  gl::ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl::BlitFramebuffer(0, 0, width(), height(), 0, 0, target.width(), target.height(), GL_COLOR_BUFFER_BIT, GL_LINEAR);
  gl::BindFramebuffer(GL_FRAMEBUFFER, target.targets_->framebuffer());
  checkGlError("OffscreenRenderer::downsampleColorInto");
}

}  // namespace dtf::render
