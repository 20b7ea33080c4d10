// Conversion between dtf::TriangleMesh / PointCloud and OpenMesh's triangle mesh, private to
// core/io (OpenMesh is linked PRIVATE to dtf_core: no public header may include this one).
#pragma once
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <string>

#include "core/geometry/triangle_mesh.h"

namespace dtf::detail {

// Default traits: float points and normals, 8-bit RGB colours, as binary PLY stores them.
using OmMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// Fills `out` (normals / colours requested when `mesh` has them). Throws InputError(where, ...)
// for indices out of range or attribute counts that differ from the vertex count.
void toOpenMesh(const TriangleMesh& mesh, OmMesh& out, const std::string& where);
TriangleMesh fromOpenMesh(const OmMesh& mesh, bool withNormals, bool withColors);

}  // namespace dtf::detail
