// Connected pieces of a triangle mesh: two triangles belong to the same piece when they share a
// vertex (vertices at the same position count as one, so a mesh written with duplicated seam
// vertices still reads as one surface). What the thin-structure measurement compares between a
// reconstruction and its truth: a mug wall that fell apart into slats, or a detached handle,
// shows as more pieces than the truth has.
#pragma once
#include <vector>

#include "core/geometry/triangle_mesh.h"

namespace dtf {

struct MeshComponents {
  std::vector<int> triangleComponent;  // per triangle: its piece, 0..count-1 (largest area first)
  std::vector<double> area;            // per piece, descending
  double totalArea = 0;
  int count() const { return static_cast<int>(area.size()); }
  // Pieces whose area is at least `fraction` of the whole (specks of marching cubes left out).
  int countAtLeast(double fraction) const;
};

MeshComponents meshComponents(const TriangleMesh& mesh);

}  // namespace dtf
