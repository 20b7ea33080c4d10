// Draws meshes, point clouds and line sets through a pinhole camera (OpenCV frame and pixel
// convention, render/pinhole_projection.h) into RenderTargets, and reads the targets back as
// images. The same class serves offscreen contexts and windows (blitColorTo). Needs its context
// current for every call, construction and destruction included.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>

#include "core/geometry/camera_intrinsics.h"
#include "render/gpu_mesh.h"
#include "render/gpu_point_cloud.h"
#include "render/render_targets.h"
#include "render/shader_program.h"

namespace dtf::render {

struct MeshStyle {
  bool lit = true;
  std::optional<Eigen::Vector3f> color;  // replaces the vertex colours (0..1) when set
};

class OffscreenRenderer {
 public:
  OffscreenRenderer(int width, int height);
  int width() const { return targets_->width(); }
  int height() const { return targets_->height(); }
  void resize(int width, int height);  // targets are recreated (contents lost)

  // The image of `camera` fills the targets (a different target size rescales it).
  void setCamera(const CameraIntrinsics& camera, float nearMetres = 0.01f, float farMetres = 100.f);
  const Eigen::Matrix4f& projection() const { return projection_; }
  void setBackground(const Eigen::Vector3f& rgb) { background_ = rgb; }
  // Screenshots with a transparent background: clear() clears colour to (0, 0, 0, 0) instead, so
  // the colour target holds premultiplied alpha (everything drawn is opaque, ImGui blends its
  // alpha over it) and a box filter of it stays right at the edges.
  void setTransparentBackground(bool transparent) { transparentBackground_ = transparent; }
  // Supersampling: point sizes and line widths are multiplied by this, so that a picture drawn at
  // N times the size and averaged down looks like the 1x one.
  void setPixelScale(float scale) { pixelScale_ = scale; }

  // Clears colour to the background, camera z and attribute to 0, ids to -1.
  void clear();
  // modelToCamera maps the mesh's coordinates to the camera frame; id goes to the id target.
  void drawMesh(GpuMesh& mesh, const Eigen::Matrix4f& modelToCamera, int id = -1, const MeshStyle& style = {});
  void drawPoints(GpuPointCloud& cloud, const Eigen::Matrix4f& modelToCamera, float pointSizePx = 2.f,
                  int id = -1, const std::optional<Eigen::Vector3f>& color = std::nullopt);
  void drawLines(GpuLines& lines, const Eigen::Matrix4f& modelToCamera, float widthPx = 1.f, int id = -1,
                 const std::optional<Eigen::Vector3f>& color = std::nullopt);
  // The 12 edges of the box [-size/2, size/2] in the frame boxToCamera maps from.
  void drawBoxLines(const Eigen::Matrix4f& boxToCamera, const Eigen::Vector3f& size, const Eigen::Vector3f& color,
                    float widthPx = 2.f, int id = -1);

  // Read-back, rows top-down as in OpenCV.
  cv::Mat readColor();        // CV_8UC3, BGR
  cv::Mat readColorAlpha();   // CV_8UC4, BGRA as stored (premultiplied with a transparent background)
  cv::Mat readDepthMetres();  // CV_32F camera z, 0 where nothing was drawn
  cv::Mat readIds();          // CV_32S, -1 where nothing was drawn
  int readIdAt(int x, int y);  // one pixel of it (x right, y down), -1 outside the picture (picking)
  cv::Mat readAttribute();    // CV_32FC3, the mesh attribute (x, y, z in channels 0, 1, 2), 0 elsewhere

  // For overlays (ImGui) drawn after the scene: only the colour target receives them.
  void bindColorOnly() { targets_->bindColorOnly(); }
  // Copies the colour target onto `framebuffer` (0: a window's) of the given size.
  void blitColorTo(unsigned framebuffer, int width, int height);
  // Averages this colour target down into `target`'s, whose size must divide this one's by 2 or 4
  // in both directions: linear blits at exactly 2:1 average 2x2 blocks, and two of them 4x4
  // blocks (a box filter; 4:1 goes through `scratch`, which is resized to the 2:1 size).
  void downsampleColorInto(OffscreenRenderer& target, OffscreenRenderer* scratch = nullptr);

 private:
  void beginDraw();
  std::unique_ptr<RenderTargets> targets_;
  ShaderProgram meshProgram_, pointsProgram_, linesProgram_;
  GpuLines unitBox_;
  Eigen::Matrix4f projection_;
  Eigen::Vector3f background_{1.f, 1.f, 1.f};
  bool transparentBackground_ = false;
  float pixelScale_ = 1.f;
};

}  // namespace dtf::render
