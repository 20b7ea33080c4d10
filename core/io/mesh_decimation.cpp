#include "core/io/mesh_decimation.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <algorithm>

#include "core/io/open_mesh_convert.h"

namespace dtf {

TriangleMesh decimateMesh(const TriangleMesh& mesh, int targetFaces, const std::string& where) {
  detail::QuietOpenMesh quiet;
  TriangleMesh colourOnly = mesh;
  colourOnly.normals.clear();
  detail::OmMesh om;
  detail::toOpenMesh(colourOnly, om, where);
  const bool withColors = !mesh.colors.empty();
  if (static_cast<int>(om.n_faces()) > targetFaces) {
    om.request_vertex_status();
    om.request_edge_status();
    om.request_face_status();
    OpenMesh::Decimater::DecimaterT<detail::OmMesh> decimater(om);
    OpenMesh::Decimater::ModQuadricT<detail::OmMesh>::Handle quadric;
    decimater.add(quadric);
    decimater.module(quadric).unset_max_err();
    decimater.initialize();
    decimater.decimate_to_faces(0, static_cast<size_t>(std::max(1, targetFaces)));
    om.garbage_collection();
  }
  return detail::fromOpenMesh(om, false, withColors);
}

}  // namespace dtf
