// Turns grid cells with known corner values into welded triangles: one vertex per crossed grid
// edge, shared by the (up to four) cells around that edge, so a closed surface comes out
// watertight. Dense and sparse marching cubes both feed it, cell by cell in the same order, so
// they produce identical meshes when they see the same cells.
#pragma once
#include <Eigen/Core>
#include <unordered_map>

#include "core/geometry/marching_cubes_grid.h"
#include "core/geometry/triangle_mesh.h"

namespace dtf {

class MarchingCubesPolygonizer {
 public:
  MarchingCubesPolygonizer(const MarchingCubesGrid& grid, float isoLevel) : grid_(grid), iso_(isoLevel) {}

  // Cell (i, j, k) (its lowest grid point), corner values in marchingCubesCase corner order.
  // Returns whether the cell produced triangles.
  bool addCell(int i, int j, int k, const float values[8]);

  // The mesh so far; normals are filled by finish().
  TriangleMesh finish();

 private:
  int edgeVertex(int i, int j, int k, int axis, float v0, float v1);

  MarchingCubesGrid grid_;
  float iso_;
  TriangleMesh mesh_;
  std::unordered_map<int64_t, int> edgeVertices_;
};

}  // namespace dtf
