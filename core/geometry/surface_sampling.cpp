#include "core/geometry/surface_sampling.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace dtf {

std::vector<Eigen::Vector3f> sampleSurfaceUniform(const TriangleMesh& mesh, int count, uint32_t seed,
                                                  std::vector<Eigen::Vector3f>* normals) {
  std::vector<double> cumulative(mesh.triangles.size());
  double total = 0;
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                          c = mesh.vertices[t[2]].cast<double>();
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative[i] = total;
  }
  if (!(total > 0)) throw std::invalid_argument("sampleSurfaceUniform: mesh has no surface area");
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<Eigen::Vector3f> points;
  points.reserve(std::max(count, 0));
  if (normals) normals->clear();
  for (int i = 0; i < count; ++i) {
    const double pickArea = uniform(rng) * total;
    size_t tri = std::upper_bound(cumulative.begin(), cumulative.end(), pickArea) - cumulative.begin();
    tri = std::min(tri, cumulative.size() - 1);
    const auto& t = mesh.triangles[tri];
    const Eigen::Vector3f &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    // sqrt warps the first barycentric coordinate so the density is uniform over the triangle.
    const float r1 = static_cast<float>(std::sqrt(uniform(rng))), r2 = static_cast<float>(uniform(rng));
    points.push_back((1 - r1) * a + r1 * (1 - r2) * b + r1 * r2 * c);
    if (normals) normals->push_back((b - a).cross(c - a).normalized());
  }
  return points;
}

}  // namespace dtf
