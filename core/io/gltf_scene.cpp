#include "core/io/gltf_scene.h"

namespace dtf {

GltfLines boxEdgeLines(const Eigen::Vector3d& size, const Eigen::Vector3f& color) {
  GltfLines lines;
  lines.color = color;
  const Eigen::Vector3f h = (size / 2).cast<float>();
  // Corner i has x sign from bit 0, y from bit 1, z from bit 2; edges join corners one bit apart.
  for (int i = 0; i < 8; ++i)
    lines.points.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit)) lines.segments.emplace_back(i, i | bit);
  return lines;
}

Eigen::Matrix4d sceneToGltf(GltfFrame frame) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (frame == GltfFrame::OpenCvCamera) {
    m(1, 1) = -1;
    m(2, 2) = -1;
  }
  return m;
}

}  // namespace dtf
