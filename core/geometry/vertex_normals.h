// Per-vertex normals from a mesh's triangles: the area-weighted sum of the incident triangles'
// normals (the cross product already carries the area), normalised. Needs no field evaluations.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/geometry/triangle_mesh.h"

namespace dtf {

// One unit normal per vertex, oriented like the triangles' winding (counter-clockwise = front).
// Vertices used by no triangle (or only by degenerate ones) get (0, 0, 0).
std::vector<Eigen::Vector3f> computeVertexNormals(const TriangleMesh& mesh);

}  // namespace dtf
