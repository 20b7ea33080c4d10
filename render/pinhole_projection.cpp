#include "render/pinhole_projection.h"

#include <cmath>

namespace dtf::render {

Eigen::Matrix4f pinholeProjection(const CameraIntrinsics& camera, float nearMetres, float farMetres) {
  const double w = camera.width, h = camera.height, n = nearMetres, f = farMetres;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2.0 * camera.fx / w;
  p(0, 2) = 2.0 * (camera.cx + 0.5) / w - 1.0;
  p(1, 1) = -2.0 * camera.fy / h;
  p(1, 2) = 1.0 - 2.0 * (camera.cy + 0.5) / h;
  p(2, 2) = (f + n) / (f - n);
  p(2, 3) = -2.0 * f * n / (f - n);
  p(3, 2) = 1.0;
  return p.cast<float>();
}

}  // namespace dtf::render

namespace dtf::render {

CameraIntrinsics intrinsicsForFov(int width, int height, double verticalFovDegrees) {
  CameraIntrinsics camera;
  camera.width = width;
  camera.height = height;
  camera.fy = camera.fx = 0.5 * height / std::tan(0.5 * verticalFovDegrees * M_PI / 180.0);
  camera.cx = 0.5 * (width - 1);
  camera.cy = 0.5 * (height - 1);
  return camera;
}

}  // namespace dtf::render
