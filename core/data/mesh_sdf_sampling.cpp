#include "core/data/mesh_sdf_sampling.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/common/parallel_for.h"
#include "core/data/mesh_area_sampler.h"
#include "core/data/random.h"
#include "core/geometry/mesh_orientation.h"
#include "core/geometry/triangle_bvh.h"
#include "core/geometry/winding_number.h"

namespace dtf {

SdfSamples sampleMeshSdf(const TriangleMesh& input, const SdfSampleOptions& options, uint64_t seed, int threads) {
  TriangleMesh mesh = input;
  orientFacetsOutward(mesh);
  MeshAreaSampler surface(mesh);
  // The same stream layout as sampleSdf: near-surface (coarse, then fine), uniform, then surface.
  Rng rng(hashSeeds(seed, 0x5df5a3b1eULL));
  SdfSamples out;
  out.points = sdfVolumePoints(surface, rng, options);
  const int nSurface = std::max(options.surfaceSamples, 0);
  std::vector<size_t> surfaceTriangles(nSurface);
  out.surfacePoints.reserve(nSurface);
  for (int i = 0; i < nSurface; ++i) out.surfacePoints.push_back(surface.sample(rng, &surfaceTriangles[i]));

  const TriangleBvh bvh(mesh);
  const WindingNumberIndex winding(mesh);
  out.sdf.assign(out.points.size(), 0.0f);
  parallelFor(static_cast<int>(out.points.size()), threads, [&](int i) {
    const float d = bvh.distance(out.points[i]);
    out.sdf[i] = winding.windingNumber(out.points[i]) >= 0.5 ? -d : d;
  });
  out.surfaceNormals.reserve(nSurface);
  for (int i = 0; i < nSurface; ++i) out.surfaceNormals.push_back(surface.triangleNormal(surfaceTriangles[i]));
  return out;
}

}  // namespace dtf
