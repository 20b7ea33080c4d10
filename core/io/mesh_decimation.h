// Reducing a mesh to a triangle budget by OpenMesh's quadric-error edge collapses (Garland and
// Heckbert 1997), for scans of 10^5 triangles that a scene renders as a few thousand. A collapse
// removes one vertex and keeps the other as it was, so the surviving vertices keep their normals
// and colours exactly (the colour range cannot grow).
#pragma once
#include <string>

#include "core/geometry/triangle_mesh.h"

namespace dtf {

// At most `targetFaces` triangles where the collapses allow it (a mesh already within the budget
// is returned as OpenMesh reads it: same triangles). Normals are not kept (recompute them);
// colours are. `where` names the mesh in the InputError thrown for bad indices or attribute
// counts. Vertices of non-manifold triangles are duplicated first (core/io/mesh_file.h's rule).
TriangleMesh decimateMesh(const TriangleMesh& mesh, int targetFaces, const std::string& where);

}  // namespace dtf
