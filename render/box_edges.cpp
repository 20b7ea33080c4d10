#include "render/box_edges.h"

namespace dtf::render {

std::vector<Eigen::Vector3f> boxEdges(const Eigen::Vector3f& size) {
  // Corner k has coordinate bit i set when its i-th coordinate is +size/2; an edge joins corners
  // differing in exactly one bit.
  auto corner = [&](int k) {
    return Eigen::Vector3f((k & 1 ? 0.5f : -0.5f) * size.x(), (k & 2 ? 0.5f : -0.5f) * size.y(),
                           (k & 4 ? 0.5f : -0.5f) * size.z());
  };
  std::vector<Eigen::Vector3f> endpoints;
  for (int k = 0; k < 8; ++k)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(k & bit)) {
        endpoints.push_back(corner(k));
        endpoints.push_back(corner(k | bit));
      }
  return endpoints;
}

}  // namespace dtf::render
