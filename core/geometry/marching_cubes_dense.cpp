#include "core/geometry/marching_cubes_dense.h"

#include <algorithm>
#include <stdexcept>

#include "core/geometry/marching_cubes_polygonizer.h"

namespace dtf {

TriangleMesh marchingCubesDense(const BatchedField& field, const MarchingCubesGrid& grid, float isoLevel,
                                MarchingCubesStats* stats, size_t maxBatch) {
  if (grid.resolution < 1 || !(grid.halfExtent > 0)) throw std::invalid_argument("marchingCubesDense: bad grid");
  const int n = grid.resolution + 1;
  const size_t slab = static_cast<size_t>(n) * n;
  MarchingCubesStats local;
  std::vector<float> values(slab * n);
  std::vector<Eigen::Vector3f> points;
  std::vector<float> sdf;
  // Batches of whole rows of points, never more than maxBatch.
  const size_t rowsPerBatch = std::max<size_t>(1, std::min(maxBatch, slab * n) / n);
  for (size_t row0 = 0; row0 < static_cast<size_t>(n) * n; row0 += rowsPerBatch) {
    const size_t row1 = std::min<size_t>(row0 + rowsPerBatch, static_cast<size_t>(n) * n);
    points.clear();
    for (size_t r = row0; r < row1; ++r)
      for (int i = 0; i < n; ++i) points.push_back(grid.point(i, static_cast<int>(r % n), static_cast<int>(r / n)));
    field(points, sdf);
    if (sdf.size() != points.size()) throw std::runtime_error("marchingCubesDense: field returned the wrong count");
    std::copy(sdf.begin(), sdf.end(), values.begin() + row0 * n);
    local.fieldEvaluations += points.size();
    ++local.fieldCalls;
  }
  MarchingCubesPolygonizer polygonizer(grid, isoLevel);
  float corner[8];
  for (int k = 0; k < grid.resolution; ++k)
    for (int j = 0; j < grid.resolution; ++j)
      for (int i = 0; i < grid.resolution; ++i) {
        for (int c = 0; c < 8; ++c) corner[c] = values[grid.pointIndex(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))];
        if (polygonizer.addCell(i, j, k, corner)) ++local.surfaceCells;
      }
  if (stats) *stats = local;
  return polygonizer.finish();
}

}  // namespace dtf
