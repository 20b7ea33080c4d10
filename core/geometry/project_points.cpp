#include "core/geometry/project_points.h"

#include <limits>

namespace dtf {

std::vector<Eigen::Vector2f> projectPoints(const std::vector<Eigen::Vector3f>& points, const CameraIntrinsics& camera) {
  std::vector<Eigen::Vector2f> pixels;
  pixels.reserve(points.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const auto& p : points) {
    if (p.z() <= 0)
      pixels.emplace_back(nan, nan);
    else
      pixels.push_back(camera.project(p.cast<double>()).cast<float>());
  }
  return pixels;
}

}  // namespace dtf
