#include "core/data/sdf_sampling.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/data/mesh_area_sampler.h"
#include "core/data/random.h"

namespace dtf {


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
  MeshAreaSampler surface(shape.mesh);
  Rng rng(hashSeeds(seed, 0x5df5a3b1eULL));
  SdfSamples out;
  out.points = sdfVolumePoints(surface, rng, options);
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
