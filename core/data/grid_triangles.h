// The triangles of a regular grid of (nu + 1) x (nv + 1) vertices stored row by row from `base`
// (vertex (i, j) at base + j (nu + 1) + i): two per cell, wound so that they face the side the
// caller wants (flip when the grid's u x v points away from its normal). The table top and the
// room's walls and floors are such grids, fine enough for per-vertex shading.
#pragma once
#include "core/geometry/triangle_mesh.h"

namespace dtf {

inline void appendGridTriangles(TriangleMesh& mesh, int base, int nu, int nv, bool flip) {
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const int a = base + j * (nu + 1) + i, b = a + 1, c = a + nu + 1, d = c + 1;
      if (!flip) {
        mesh.triangles.emplace_back(a, b, d);
        mesh.triangles.emplace_back(a, d, c);
      } else {
        mesh.triangles.emplace_back(a, d, b);
        mesh.triangles.emplace_back(a, c, d);
      }
    }
}

}  // namespace dtf
