#include "core/data/shape_instance.h"

#include <cmath>
#include <memory>

#include "core/data/metric_shape.h"
#include "core/geometry/marching_cubes_sparse.h"

namespace dtf {

ShapeInstance generateShape(Category category, uint64_t seed, const ShapeMeshOptions& options) {
  Rng rng(hashSeeds(seed, 0x5ba9e5ULL));
  return generateShape(category, sampleShapeParams(category, rng), options);
}

ShapeInstance generateShape(Category category, const ShapeParams& params, const ShapeMeshOptions& options) {
  auto metric = std::make_shared<MetricShape>(buildMetricShape(category, params));
  ShapeInstance s;
  s.category = category;
  s.params = params;
  s.partNames = metric->partNames;
  const Eigen::Vector3f centre = metric->bounds.center();
  const Eigen::Vector3f extent = metric->bounds.sizes();
  const float L = extent.norm();
  s.metricSize = extent.cast<double>();
  s.metricScale = L;
  s.sdf = [metric, centre, L](const Eigen::Vector3f& p) { return metric->eval(p * L + centre, nullptr) / L; };
  s.part = [metric, centre, L](const Eigen::Vector3f& p) {
    int k = 0;
    metric->eval(p * L + centre, &k);
    return k;
  };

  MarchingCubesGrid grid;
  grid.halfExtent = 0.55f;
  grid.resolution = options.resolution;
  // Values within 1e-4 cells of zero are pushed off it: a grid point exactly on the surface would
  // put several mesh vertices on one spot and leave zero-area triangles.
  const float nudge = 1e-4f * grid.cellSize();
  BatchedField field = [&](const std::vector<Eigen::Vector3f>& pts, std::vector<float>& out) {
    out.resize(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
      float v = s.sdf(pts[i]);
      if (std::abs(v) < nudge) v = v < 0 ? -nudge : nudge;
      out[i] = v;
    }
  };
  s.mesh = marchingCubesSparse(field, grid);
  s.vertexParts.resize(s.mesh.vertices.size());
  for (size_t i = 0; i < s.mesh.vertices.size(); ++i) s.vertexParts[i] = static_cast<uint8_t>(s.part(s.mesh.vertices[i]));
  return s;
}

std::vector<float> evaluateSdf(const ShapeInstance& shape, const std::vector<Eigen::Vector3f>& points) {
  std::vector<float> out(points.size());
  for (size_t i = 0; i < points.size(); ++i) out[i] = shape.sdf(points[i]);
  return out;
}

}  // namespace dtf
