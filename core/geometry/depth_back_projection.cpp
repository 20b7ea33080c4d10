#include "core/geometry/depth_back_projection.h"

#include <cmath>
#include <stdexcept>

namespace dtf {

std::vector<Eigen::Vector3f> backProjectDepth(const cv::Mat& depth, const CameraIntrinsics& camera,
                                              const cv::Mat& mask, std::vector<Eigen::Vector2i>* pixels) {
  if (depth.type() != CV_16UC1 && depth.type() != CV_32FC1)
    throw std::invalid_argument("backProjectDepth: depth must be CV_16UC1 (mm) or CV_32FC1 (m)");
  if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != depth.size()))
    throw std::invalid_argument("backProjectDepth: mask must be CV_8UC1 of the depth's size");
  std::vector<Eigen::Vector3f> points;
  if (pixels) pixels->clear();
  const bool millimetres = depth.type() == CV_16UC1;
  for (int v = 0; v < depth.rows; ++v) {
    const uint8_t* m = mask.empty() ? nullptr : mask.ptr<uint8_t>(v);
    for (int u = 0; u < depth.cols; ++u) {
      if (m && m[u] == 0) continue;
      double z = millimetres ? depth.at<uint16_t>(v, u) / 1000.0 : depth.at<float>(v, u);
      if (!(z > 0) || !std::isfinite(z)) continue;
      points.push_back(camera.backProject(u, v, z).cast<float>());
      if (pixels) pixels->emplace_back(u, v);
    }
  }
  return points;
}

}  // namespace dtf
