#include "core/geometry/box_corners.h"

namespace dtf {

Eigen::Matrix<double, 3, 8> boxCorners(const ObjectPose& pose) {
  static const double sx[8] = {1, 1, -1, -1, 1, 1, -1, -1};
  static const double sy[8] = {1, 1, 1, 1, -1, -1, -1, -1};
  static const double sz[8] = {1, -1, 1, -1, 1, -1, 1, -1};
  Eigen::Matrix<double, 3, 8> corners;
  const Eigen::Vector3d h = pose.size / 2;
  for (int i = 0; i < 8; ++i) corners.col(i) = pose.R * Eigen::Vector3d(sx[i] * h.x(), sy[i] * h.y(), sz[i] * h.z()) + pose.t;
  return corners;
}

const std::array<std::array<int, 2>, 12>& boxCornerEdges() {
  static const std::array<std::array<int, 2>, 12> edges = [] {
    std::array<std::array<int, 2>, 12> list{};
    int n = 0;
    for (int i = 0; i < 8; ++i)
      for (int bit = 1; bit < 8; bit <<= 1)
        if (!(i & bit)) list[n++] = {i, i | bit};
    return list;
  }();
  return edges;
}

}  // namespace dtf
