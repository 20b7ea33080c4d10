#include "core/field/field_mesh.h"

#include <algorithm>
#include <thread>

#include "core/geometry/marching_cubes_dense.h"
#include "core/geometry/marching_cubes_sparse.h"
#include "core/geometry/vertex_normals.h"

namespace dtf::field {
namespace {

// Splits each marching-cubes batch into `threads` contiguous parts evaluated concurrently (the
// evaluator is read-only, so the parts share it).
BatchedField threadedField(const FieldEvaluator& field, int threads) {
  if (threads <= 1) return field.batched();
  return [&field, threads](const std::vector<Eigen::Vector3f>& pts, std::vector<float>& out) {
    out.resize(pts.size());
    const size_t minPart = 2048;
    const size_t parts = std::min<size_t>(static_cast<size_t>(threads), std::max<size_t>(1, pts.size() / minPart));
    if (parts <= 1) {
      field.sdf(pts, out);
      return;
    }
    const size_t step = (pts.size() + parts - 1) / parts;
    std::vector<std::thread> workers;
    for (size_t p = 1; p < parts; ++p)
      workers.emplace_back([&, p] {
        const size_t b = p * step, e = std::min(pts.size(), b + step);
        if (b >= e) return;
        std::vector<Eigen::Vector3f> part(pts.begin() + static_cast<long>(b), pts.begin() + static_cast<long>(e));
        std::vector<float> values;
        field.sdf(part, values);
        std::copy(values.begin(), values.end(), out.begin() + static_cast<long>(b));
      });
    std::vector<Eigen::Vector3f> first(pts.begin(), pts.begin() + static_cast<long>(std::min(step, pts.size())));
    std::vector<float> values;
    field.sdf(first, values);
    std::copy(values.begin(), values.end(), out.begin());
    for (auto& w : workers) w.join();
  };
}

}  // namespace

TriangleMesh extractShapeMesh(const FieldEvaluator& field, const ShapeMeshOptions& options, MarchingCubesStats* stats) {
  MarchingCubesGrid grid;
  grid.resolution = options.resolution;
  const BatchedField f = threadedField(field, options.threads);
  TriangleMesh mesh;
  if (options.sparse) {
    SparseMarchingCubesOptions sparse;
    sparse.lipschitzBound = options.lipschitzBound;
    mesh = marchingCubesSparse(f, grid, sparse, stats);
  } else {
    mesh = marchingCubesDense(f, grid, 0.f, stats);
  }
  if (options.normals) mesh.normals = computeVertexNormals(mesh);
  return mesh;
}

}  // namespace dtf::field
