#include "core/geometry/marching_cubes_polygonizer.h"

#include "core/geometry/marching_cubes_cases.h"
#include "core/geometry/vertex_normals.h"

namespace dtf {

int MarchingCubesPolygonizer::edgeVertex(int i, int j, int k, int axis, float v0, float v1) {
  const int64_t key = grid_.pointIndex(i, j, k) * 3 + axis;
  auto [it, inserted] = edgeVertices_.try_emplace(key, static_cast<int>(mesh_.vertices.size()));
  if (inserted) {
    // Computed from the edge alone (lower end first), whichever cell asks first.
    const Eigen::Vector3f p0 = grid_.point(i, j, k);
    const Eigen::Vector3f p1 = grid_.point(i + (axis == 0), j + (axis == 1), k + (axis == 2));
    const float t = (iso_ - v0) / (v1 - v0);
    mesh_.vertices.push_back(p0 + t * (p1 - p0));
  }
  return it->second;
}

bool MarchingCubesPolygonizer::addCell(int i, int j, int k, const float values[8]) {
  int pattern = 0;
  for (int c = 0; c < 8; ++c)
    if (values[c] < iso_) pattern |= 1 << c;
  if (pattern == 0 || pattern == 255) return false;
  int vertexOf[12];
  for (int e = 0; e < 12; ++e) vertexOf[e] = -1;
  for (const auto& tri : marchingCubesCase(pattern)) {
    int ids[3];
    for (int m = 0; m < 3; ++m) {
      const int e = tri[m];
      if (vertexOf[e] < 0) {
        const int c0 = marchingCubesEdgeCorner(e), axis = marchingCubesEdgeAxis(e);
        const int c1 = c0 | (1 << axis);
        vertexOf[e] = edgeVertex(i + (c0 & 1), j + ((c0 >> 1) & 1), k + ((c0 >> 2) & 1), axis, values[c0], values[c1]);
      }
      ids[m] = vertexOf[e];
    }
    mesh_.triangles.emplace_back(ids[0], ids[1], ids[2]);
  }
  return true;
}

TriangleMesh MarchingCubesPolygonizer::finish() {
  mesh_.normals = computeVertexNormals(mesh_);
  edgeVertices_.clear();
  return std::move(mesh_);
}

}  // namespace dtf
