#include "core/io/mesh_file.h"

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
std::string lowerExtension(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string meshExtension(const fs::path& file) {
  std::string ext = lowerExtension(file);
  if (ext != ".ply" && ext != ".obj") throw InputError(file.string(), "unsupported mesh format '" + ext + "' (use .ply or .obj)");
  return ext;
}
}  // namespace

TriangleMesh readTriangleMesh(const fs::path& file) {
  const std::string ext = meshExtension(file);
  detail::checkMeshFileBeforeReading(file, ext);
  detail::QuietOpenMesh quiet;
  OmMesh mesh;
  mesh.request_vertex_normals();
  mesh.request_vertex_colors();
  OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::VertexColor;
  if (!OpenMesh::IO::read_mesh(mesh, file.string(), opt))
    throw InputError(file.string(), "OpenMesh could not read it as " + ext.substr(1) + " (corrupt or not a mesh)");
  if (mesh.n_vertices() == 0) throw InputError(file.string(), "contains no vertices");
  TriangleMesh out = detail::fromOpenMesh(mesh, opt.vertex_has_normal(), opt.vertex_has_color());
  detail::requireFiniteVertices(out.vertices, file);
  return out;
}

void writeTriangleMesh(const fs::path& file, const TriangleMesh& mesh) {
  const std::string ext = meshExtension(file);
  detail::QuietOpenMesh quiet;
  OmMesh om;
  detail::toOpenMesh(mesh, om, file.string());
  OpenMesh::IO::Options opt;
  if (ext == ".ply") opt += OpenMesh::IO::Options::Binary | OpenMesh::IO::Options::LSB;
  if (!mesh.normals.empty()) opt += OpenMesh::IO::Options::VertexNormal;
  // OpenMesh's OBJ writer has no vertex colours (it refuses the option), so OBJ files drop them.
  if (!mesh.colors.empty() && ext == ".ply") opt += OpenMesh::IO::Options::VertexColor;
  // OpenMesh picks the writer from the extension, and the temporary name ends in .tmp, so the
  // mesh is written to memory first. Precision 9 round-trips floats through OBJ text.
  std::ostringstream out(std::ios::binary);
  if (!OpenMesh::IO::write_mesh(om, out, ext, opt, 9)) throw InputError(file.string(), "OpenMesh failed to write the mesh");
  writeBytesAtomically(file, out.str());
}

}  // namespace dtf
