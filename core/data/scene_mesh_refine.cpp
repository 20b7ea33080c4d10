#include "core/data/scene_mesh_refine.h"

#include <Eigen/Geometry>
#include <cstdint>
#include <unordered_map>

#include "core/geometry/vertex_normals.h"

namespace dtf {
namespace {

std::uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

}  // namespace

TriangleMesh refineMeshEdges(const TriangleMesh& input, float maxEdge) {
  TriangleMesh mesh = input;
  if (mesh.normals.size() != mesh.vertices.size()) mesh.normals = computeVertexNormals(mesh);
  const bool hasColors = mesh.colors.size() == mesh.vertices.size();
  const float maxSq = maxEdge * maxEdge;
  // Each pass halves every long edge; the triangle templates (2, 3 or 4 children for 1, 2 or 3
  // split edges) keep the mesh conforming. A bounded number of passes guards against maxEdge <= 0.
  for (int pass = 0; pass < 24; ++pass) {
    std::unordered_map<std::uint64_t, int> midpoint;
    for (const auto& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        if ((mesh.vertices[a] - mesh.vertices[b]).squaredNorm() > maxSq) midpoint.emplace(edgeKey(a, b), -1);
      }
    if (midpoint.empty()) break;
    // Create midpoints in triangle order (not hash order) so the output is deterministic.
    for (const auto& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        auto it = midpoint.find(edgeKey(a, b));
        if (it == midpoint.end() || it->second >= 0) continue;
        it->second = static_cast<int>(mesh.vertices.size());
        mesh.vertices.push_back(0.5f * (mesh.vertices[a] + mesh.vertices[b]));
        const Eigen::Vector3f n = mesh.normals[a] + mesh.normals[b];
        mesh.normals.push_back(n.norm() > 1e-12f ? Eigen::Vector3f(n.normalized()) : mesh.normals[a]);
        if (hasColors) mesh.colors.push_back(0.5f * (mesh.colors[a] + mesh.colors[b]));
      }
    std::vector<Eigen::Vector3i> out;
    out.reserve(mesh.triangles.size() * 3);
    for (const auto& t : mesh.triangles) {
      int m[3];
      int count = 0;
      for (int k = 0; k < 3; ++k) {
        auto it = midpoint.find(edgeKey(t[k], t[(k + 1) % 3]));
        m[k] = it == midpoint.end() ? -1 : it->second;
        count += m[k] >= 0;
      }
      if (count == 0) {
        out.push_back(t);
      } else if (count == 3) {
        out.emplace_back(t[0], m[0], m[2]);
        out.emplace_back(m[0], t[1], m[1]);
        out.emplace_back(m[2], m[1], t[2]);
        out.emplace_back(m[0], m[1], m[2]);
      } else {
        // Rotate so that edge 0 (t0-t1) is split; then edge 1 (t1-t2) and/or edge 2 (t2-t0).
        int r = 0;
        while (m[r] < 0) ++r;
        const int v0 = t[r], v1 = t[(r + 1) % 3], v2 = t[(r + 2) % 3];
        const int m0 = m[r], m1 = m[(r + 1) % 3], m2 = m[(r + 2) % 3];
        if (count == 1) {
          out.emplace_back(v0, m0, v2);
          out.emplace_back(m0, v1, v2);
        } else if (m1 >= 0) {  // edges 0 and 1
          out.emplace_back(v0, m0, v2);
          out.emplace_back(m0, v1, m1);
          out.emplace_back(m0, m1, v2);
        } else {  // edges 0 and 2 (m2 >= 0)
          out.emplace_back(v0, m0, m2);
          out.emplace_back(m0, v1, v2);
          out.emplace_back(m0, v2, m2);
        }
      }
    }
    mesh.triangles = std::move(out);
  }
  return mesh;
}

}  // namespace dtf
