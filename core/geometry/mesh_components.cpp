#include "core/geometry/mesh_components.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <map>
#include <numeric>
#include <tuple>

namespace dtf {

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[static_cast<size_t>(x)] != x) x = parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
    return x;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
  }
};

}  // namespace

int MeshComponents::countAtLeast(double fraction) const {
  return static_cast<int>(std::count_if(area.begin(), area.end(), [&](double a) { return a >= fraction * totalArea; }));
}

MeshComponents meshComponents(const TriangleMesh& mesh) {
  // Weld by exact position: marching cubes and the PLY writer keep positions bit-equal.
  std::map<std::tuple<float, float, float>, int> byPosition;
  std::vector<int> welded(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3f& v = mesh.vertices[i];
    welded[i] = byPosition.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(byPosition.size())).first->second;
  }
  UnionFind sets(byPosition.size());
  for (const Eigen::Vector3i& t : mesh.triangles) {
    sets.unite(welded[static_cast<size_t>(t[0])], welded[static_cast<size_t>(t[1])]);
    sets.unite(welded[static_cast<size_t>(t[0])], welded[static_cast<size_t>(t[2])]);
  }
  std::map<int, int> rootIndex;  // root -> piece before sorting
  std::vector<int> piece(mesh.triangles.size());
  std::vector<double> area;
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Eigen::Vector3i& t = mesh.triangles[f];
    const int root = sets.find(welded[static_cast<size_t>(t[0])]);
    auto [it, fresh] = rootIndex.try_emplace(root, static_cast<int>(area.size()));
    if (fresh) area.push_back(0);
    piece[f] = it->second;
    const Eigen::Vector3d a = mesh.vertices[static_cast<size_t>(t[0])].cast<double>();
    area[static_cast<size_t>(it->second)] +=
        0.5 * (mesh.vertices[static_cast<size_t>(t[1])].cast<double>() - a).cross(mesh.vertices[static_cast<size_t>(t[2])].cast<double>() - a).norm();
  }
  std::vector<int> order(area.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return area[static_cast<size_t>(a)] > area[static_cast<size_t>(b)]; });
  std::vector<int> rank(area.size());
  MeshComponents out;
  for (size_t r = 0; r < order.size(); ++r) {
    rank[static_cast<size_t>(order[r])] = static_cast<int>(r);
    out.area.push_back(area[static_cast<size_t>(order[r])]);
    out.totalArea += out.area.back();
  }
  out.triangleComponent.resize(piece.size());
  for (size_t f = 0; f < piece.size(); ++f) out.triangleComponent[f] = rank[static_cast<size_t>(piece[f])];
  return out;
}

}  // namespace dtf
