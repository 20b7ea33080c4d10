#include "core/data/mesh_area_sampler.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dtf {

MeshAreaSampler::MeshAreaSampler(const TriangleMesh& mesh) : mesh_(mesh) {
  cumulative_.reserve(mesh.triangles.size());
  double total = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                          c = mesh.vertices[t[2]].cast<double>();
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative_.push_back(total);
  }
  if (!(total > 0)) throw std::invalid_argument("SDF sampling: the mesh has no area");
}

Eigen::Vector3f MeshAreaSampler::sample(Rng& rng, size_t* triangle) const {
  const double pick = rng.uniform() * cumulative_.back();
  size_t tri = std::upper_bound(cumulative_.begin(), cumulative_.end(), pick) - cumulative_.begin();
  tri = std::min(tri, cumulative_.size() - 1);
  if (triangle) *triangle = tri;
  const auto& t = mesh_.triangles[tri];
  const float r1 = static_cast<float>(std::sqrt(rng.uniform())), r2 = static_cast<float>(rng.uniform());
  return (1 - r1) * mesh_.vertices[t[0]] + r1 * (1 - r2) * mesh_.vertices[t[1]] + r1 * r2 * mesh_.vertices[t[2]];
}

Eigen::Vector3f MeshAreaSampler::triangleNormal(size_t tri) const {
  const auto& t = mesh_.triangles[tri];
  return (mesh_.vertices[t[1]] - mesh_.vertices[t[0]]).cross(mesh_.vertices[t[2]] - mesh_.vertices[t[0]]).normalized();
}

std::vector<Eigen::Vector3f> sdfVolumePoints(const MeshAreaSampler& surface, Rng& rng, const SdfSampleOptions& options) {
  const int nVolume = std::max(options.volumeSamples, 0);
  const int nUniform = static_cast<int>(std::lround(nVolume * std::clamp(options.uniformFraction, 0.0, 1.0)));
  const int nNear = nVolume - nUniform;
  const int nCoarse = nNear / 2;
  std::vector<Eigen::Vector3f> points;
  points.reserve(nVolume);
  for (int i = 0; i < nNear; ++i) {
    const float sigma = i < nCoarse ? options.coarseStd : options.fineStd;
    Eigen::Vector3f p = surface.sample(rng);
    for (int a = 0; a < 3; ++a) p[a] += static_cast<float>(rng.normal()) * sigma;
    points.push_back(p);
  }
  const float b = options.cubeHalfExtent;
  for (int i = 0; i < nUniform; ++i) {
    Eigen::Vector3f p;
    for (int a = 0; a < 3; ++a) p[a] = static_cast<float>(rng.uniform(-b, b));
    points.push_back(p);
  }
  return points;
}

}  // namespace dtf
