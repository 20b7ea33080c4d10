#include "core/io/open_mesh_convert.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"

namespace dtf::detail {

namespace {
OpenMesh::Vec3uc toBytes(const Eigen::Vector3f& c) {
  auto q = [](float x) { return static_cast<unsigned char>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f)); };
  return {q(c.x()), q(c.y()), q(c.z())};
}
}  // namespace

void toOpenMesh(const TriangleMesh& mesh, OmMesh& out, const std::string& where) {
  const size_t n = mesh.vertices.size();
  const bool normals = !mesh.normals.empty(), colors = !mesh.colors.empty();
  if (normals && mesh.normals.size() != n)
    throw InputError(where, std::to_string(mesh.normals.size()) + " normals for " + std::to_string(n) + " vertices");
  if (colors && mesh.colors.size() != n)
    throw InputError(where, std::to_string(mesh.colors.size()) + " colours for " + std::to_string(n) + " vertices");
  if (normals) out.request_vertex_normals();
  if (colors) out.request_vertex_colors();
  auto addVertex = [&](size_t i) {
    const Eigen::Vector3f& p = mesh.vertices[i];
    OmMesh::VertexHandle vh = out.add_vertex(OmMesh::Point(p.x(), p.y(), p.z()));
    if (normals) out.set_normal(vh, OmMesh::Normal(mesh.normals[i].x(), mesh.normals[i].y(), mesh.normals[i].z()));
    if (colors) out.set_color(vh, toBytes(mesh.colors[i]));
    return vh;
  };
  std::vector<OmMesh::VertexHandle> handles;
  handles.reserve(n);
  for (size_t i = 0; i < n; ++i) handles.push_back(addVertex(i));
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Eigen::Vector3i& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || static_cast<size_t>(t[k]) >= n)
        throw InputError(where, "triangle " + std::to_string(f) + " has vertex index " + std::to_string(t[k]) +
                                    " outside 0.." + std::to_string(n == 0 ? 0 : n - 1));
    if (out.add_face(handles[t[0]], handles[t[1]], handles[t[2]]).is_valid()) continue;
    // Non-manifold or degenerate: OpenMesh's half-edge structure cannot hold it, so give the face
    // private copies of its vertices (what OpenMesh's own importer does) rather than drop it.
    out.add_face(addVertex(t[0]), addVertex(t[1]), addVertex(t[2]));
  }
}

TriangleMesh fromOpenMesh(const OmMesh& mesh, bool withNormals, bool withColors) {
  TriangleMesh out;
  out.vertices.reserve(mesh.n_vertices());
  for (auto vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    out.vertices.emplace_back(p[0], p[1], p[2]);
    if (withNormals) {
      const auto& nn = mesh.normal(vh);
      out.normals.emplace_back(nn[0], nn[1], nn[2]);
    }
    if (withColors) {
      const auto& c = mesh.color(vh);
      out.colors.emplace_back(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f);
    }
  }
  for (auto fh : mesh.faces()) {
    std::vector<int> ids;
    for (auto vh : mesh.fv_range(fh)) ids.push_back(vh.idx());
    if (ids.size() == 3) out.triangles.emplace_back(ids[0], ids[1], ids[2]);
  }
  return out;
}

}  // namespace dtf::detail
