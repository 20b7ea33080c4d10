// Conversion between dtf::TriangleMesh / PointCloud and OpenMesh's triangle mesh, private to
// core/io (OpenMesh is linked PRIVATE to dtf_core: no public header may include this one).
#pragma once
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <string>

#include "core/geometry/triangle_mesh.h"

namespace dtf::detail {

// Default traits: float points and normals, 8-bit RGB colours, as binary PLY stores them.
using OmMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// Fills `out` (normals / colours requested when `mesh` has them). Throws InputError(where, ...)
// for indices out of range or attribute counts that differ from the vertex count.
void toOpenMesh(const TriangleMesh& mesh, OmMesh& out, const std::string& where);
TriangleMesh fromOpenMesh(const OmMesh& mesh, bool withNormals, bool withColors);

// Silences OpenMesh's log, output and error streams for its lifetime ("[OBJWriter] : write file",
// one "complex edge" line per non-manifold face): our InputErrors say what went wrong instead.
class QuietOpenMesh {
 public:
  QuietOpenMesh() : log_(omlog().is_enabled()), out_(omout().is_enabled()), err_(omerr().is_enabled()) {
    omlog().disable();
    omout().disable();
    omerr().disable();
  }
  ~QuietOpenMesh() {
    if (log_) omlog().enable();
    if (out_) omout().enable();
    if (err_) omerr().enable();
  }
  QuietOpenMesh(const QuietOpenMesh&) = delete;
  QuietOpenMesh& operator=(const QuietOpenMesh&) = delete;

 private:
  bool log_, out_, err_;
};

}  // namespace dtf::detail
