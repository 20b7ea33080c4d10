// What both marching-cubes variants share: the sampling grid (a cube [-b, b]^3 cut into N^3
// cells), the batched field they evaluate, and the counts they report. Batched because the field
// in the app is a neural network: one call per few thousand points, not one per point.
#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace dtf {

// Fills sdf (resized by the callee to pts.size()) with the field at each point: negative inside,
// positive outside.
using BatchedField = std::function<void(const std::vector<Eigen::Vector3f>& pts, std::vector<float>& sdf)>;

struct MarchingCubesGrid {
  float halfExtent = 0.55f;  // b: the cube [-b, b]^3; 0.55 leaves a margin around a diagonal-1 shape
  int resolution = 64;       // N cells per axis, (N + 1)^3 grid points

  float cellSize() const { return 2 * halfExtent / static_cast<float>(resolution); }
  // Grid point (i, j, k), 0..N each. Both variants compute positions only through this, so the
  // same index gives bit-identical coordinates (and the same field value) in both.
  float coordinate(int i) const { return -halfExtent + 2 * halfExtent * static_cast<float>(i) / static_cast<float>(resolution); }
  Eigen::Vector3f point(int i, int j, int k) const { return {coordinate(i), coordinate(j), coordinate(k)}; }
  // Linear index of grid point (i, j, k), i fastest.
  int64_t pointIndex(int i, int j, int k) const {
    const int64_t n = resolution + 1;
    return (static_cast<int64_t>(k) * n + j) * n + i;
  }
};

struct MarchingCubesStats {
  size_t fieldEvaluations = 0;  // points passed to the field in total
  size_t fieldCalls = 0;        // number of batched calls
  size_t surfaceCells = 0;      // cells the surface crosses (those that produced triangles)
};

}  // namespace dtf
