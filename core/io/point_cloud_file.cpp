#include "core/io/point_cloud_file.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <algorithm>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/io/mesh_file_check.h"
#include "core/io/open_mesh_convert.h"

namespace dtf {

namespace fs = std::filesystem;
using detail::OmMesh;

namespace {
void requirePly(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".ply") throw InputError(file.string(), "point clouds are read and written as .ply, not '" + ext + "'");
}
}  // namespace

PointCloud readPointCloudPly(const fs::path& file) {
  requirePly(file);
  detail::checkMeshFileBeforeReading(file, ".ply");
  detail::QuietOpenMesh quiet;
  OmMesh mesh;
  mesh.request_vertex_colors();
  OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexColor;
  if (!OpenMesh::IO::read_mesh(mesh, file.string(), opt))
    throw InputError(file.string(), "OpenMesh could not read it as PLY (corrupt or not a point cloud)");
  if (mesh.n_vertices() == 0) throw InputError(file.string(), "contains no points");
  TriangleMesh asMesh = detail::fromOpenMesh(mesh, false, opt.vertex_has_color());
  detail::requireFiniteVertices(asMesh.vertices, file);
  return PointCloud{std::move(asMesh.vertices), std::move(asMesh.colors)};
}

void writePointCloudPly(const fs::path& file, const PointCloud& cloud) {
  requirePly(file);
  TriangleMesh asMesh;
  asMesh.vertices = cloud.points;
  asMesh.colors = cloud.colors;
  detail::QuietOpenMesh quiet;
  OmMesh om;
  detail::toOpenMesh(asMesh, om, file.string());
  OpenMesh::IO::Options opt = OpenMesh::IO::Options::Binary | OpenMesh::IO::Options::LSB;
  if (!cloud.colors.empty()) opt += OpenMesh::IO::Options::VertexColor;
  std::ostringstream out(std::ios::binary);
  if (!OpenMesh::IO::write_mesh(om, out, ".ply", opt)) throw InputError(file.string(), "OpenMesh failed to write the point cloud");
  writeBytesAtomically(file, out.str());
}

}  // namespace dtf
