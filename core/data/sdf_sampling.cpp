#include "core/data/sdf_sampling.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/data/random.h"

namespace dtf {

namespace {
// Area-weighted random points on a mesh (written here rather than reusing the geometry sampler,
// which draws through std::uniform_real_distribution and so differs across standard libraries).
class MeshSurfaceSampler {
 public:
  explicit MeshSurfaceSampler(const TriangleMesh& mesh) : mesh_(mesh) {
    cumulative_.reserve(mesh.triangles.size());
    double total = 0;
    for (const auto& t : mesh.triangles) {
      Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                      c = mesh.vertices[t[2]].cast<double>();
      total += 0.5 * (b - a).cross(c - a).norm();
      cumulative_.push_back(total);
    }
    if (!(total > 0)) throw std::invalid_argument("sampleSdf: the shape's mesh has no area");
  }
  // A point and the index of its triangle.
  Eigen::Vector3f sample(Rng& rng, size_t* triangle = nullptr) const {
    double pick = rng.uniform() * cumulative_.back();
    size_t tri = std::upper_bound(cumulative_.begin(), cumulative_.end(), pick) - cumulative_.begin();
    tri = std::min(tri, cumulative_.size() - 1);
    if (triangle) *triangle = tri;
    const auto& t = mesh_.triangles[tri];
    float r1 = static_cast<float>(std::sqrt(rng.uniform())), r2 = static_cast<float>(rng.uniform());
    return (1 - r1) * mesh_.vertices[t[0]] + r1 * (1 - r2) * mesh_.vertices[t[1]] + r1 * r2 * mesh_.vertices[t[2]];
  }
  Eigen::Vector3f triangleNormal(size_t tri) const {
    const auto& t = mesh_.triangles[tri];
    return (mesh_.vertices[t[1]] - mesh_.vertices[t[0]]).cross(mesh_.vertices[t[2]] - mesh_.vertices[t[0]]).normalized();
  }

 private:
  const TriangleMesh& mesh_;
  std::vector<double> cumulative_;
};
}  // namespace

Eigen::Vector3f sdfGradient(const ShapeInstance& shape, const Eigen::Vector3f& p, float step) {
  Eigen::Vector3f g;
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3f d = Eigen::Vector3f::Zero();
    d[a] = step;
    g[a] = shape.sdf(p + d) - shape.sdf(p - d);
  }
  float n = g.norm();
  return n > 0 ? Eigen::Vector3f(g / n) : Eigen::Vector3f::Zero();
}

SdfSamples sampleSdf(const ShapeInstance& shape, const SdfSampleOptions& options, uint64_t seed) {
  MeshSurfaceSampler surface(shape.mesh);
  Rng rng(hashSeeds(seed, 0x5df5a3b1eULL));
  SdfSamples out;
  const int nVolume = std::max(options.volumeSamples, 0);
  const int nUniform = static_cast<int>(std::lround(nVolume * std::clamp(options.uniformFraction, 0.0, 1.0)));
  const int nNear = nVolume - nUniform;
  const int nCoarse = nNear / 2;
  out.points.reserve(nVolume);
  for (int i = 0; i < nNear; ++i) {
    const float sigma = i < nCoarse ? options.coarseStd : options.fineStd;
    Eigen::Vector3f p = surface.sample(rng);
    for (int a = 0; a < 3; ++a) p[a] += static_cast<float>(rng.normal()) * sigma;
    out.points.push_back(p);
  }
  const float b = options.cubeHalfExtent;
  for (int i = 0; i < nUniform; ++i) {
    Eigen::Vector3f p;
    for (int a = 0; a < 3; ++a) p[a] = static_cast<float>(rng.uniform(-b, b));
    out.points.push_back(p);
  }
  out.sdf = evaluateSdf(shape, out.points);

  const int nSurface = std::max(options.surfaceSamples, 0);
  out.surfacePoints.reserve(nSurface);
  out.surfaceNormals.reserve(nSurface);
  for (int i = 0; i < nSurface; ++i) {
    size_t tri = 0;
    Eigen::Vector3f p = surface.sample(rng, &tri);
    Eigen::Vector3f g = sdfGradient(shape, p);
    const float d = shape.sdf(p);
    Eigen::Vector3f q = p - d * g;
    if (std::abs(shape.sdf(q)) < std::abs(d)) {
      p = q;
      g = sdfGradient(shape, p);
    }
    // The analytic gradient is the surface's normal (where the mesh is coarser than a thin wall the
    // projection may land on the wall's other side, and then the facet's normal would be wrong);
    // only where it vanishes (never seen, but possible on a medial point) the facet's is used.
    if (g.squaredNorm() < 0.5f) g = surface.triangleNormal(tri);
    out.surfacePoints.push_back(p);
    out.surfaceNormals.push_back(g);
  }
  return out;
}

}  // namespace dtf
