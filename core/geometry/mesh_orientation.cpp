#include "core/geometry/mesh_orientation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "core/geometry/winding_number.h"

namespace dtf {

namespace {

uint64_t edgeKey(int a, int b) {
  const auto lo = static_cast<uint64_t>(std::min(a, b)), hi = static_cast<uint64_t>(std::max(a, b));
  return (hi << 32) | lo;
}

// Distance of the probes in front of and behind a facet, relative to the piece's box diagonal
// (1e-3 of a diagonal-1 shape: well inside the thinnest walls of the categories).
constexpr double kProbe = 1e-3;
// Probes per piece at most (spread over its facets); enough for a clear majority.
constexpr int kMaxProbes = 512;

}  // namespace

int orientFacetsOutward(TriangleMesh& mesh) {
  const int n = static_cast<int>(mesh.triangles.size());
  if (n == 0) return 0;
  // Facets of each undirected edge, with whether the facet runs it from its lower vertex.
  std::unordered_map<uint64_t, std::vector<std::pair<int, bool>>> edges;
  edges.reserve(static_cast<size_t>(n) * 2);
  for (int t = 0; t < n; ++t)
    for (int e = 0; e < 3; ++e) {
      const int a = mesh.triangles[t][e], b = mesh.triangles[t][(e + 1) % 3];
      edges[edgeKey(a, b)].emplace_back(t, a < b);
    }
  auto runsFromLower = [&](int t, uint64_t key) {
    for (int e = 0; e < 3; ++e) {
      const int a = mesh.triangles[t][e], b = mesh.triangles[t][(e + 1) % 3];
      if (edgeKey(a, b) == key) return a < b;
    }
    return false;
  };

  // Walk: flip[t] so that every manifold edge inside a piece is run once each way.
  std::vector<char> flip(n, 0);
  std::vector<int> piece(n, -1);
  std::vector<std::vector<int>> pieces;
  for (int seed = 0; seed < n; ++seed) {
    if (piece[seed] >= 0) continue;
    const int id = static_cast<int>(pieces.size());
    pieces.emplace_back();
    std::vector<int> stack = {seed};
    piece[seed] = id;
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      pieces[id].push_back(t);
      for (int e = 0; e < 3; ++e) {
        const int a = mesh.triangles[t][e], b = mesh.triangles[t][(e + 1) % 3];
        const uint64_t key = edgeKey(a, b);
        const auto& users = edges[key];
        if (users.size() != 2) continue;  // border or non-manifold: no constraint
        const int u = users[0].first == t ? users[1].first : users[0].first;
        if (u == t || piece[u] >= 0) continue;
        // Consistent when the two facets, as they will be, run the edge in opposite directions.
        const bool tDir = runsFromLower(t, key) != static_cast<bool>(flip[t]);
        flip[u] = (runsFromLower(u, key) == tDir) ? 1 : 0;
        piece[u] = id;
        stack.push_back(u);
      }
    }
  }
  for (int t = 0; t < n; ++t)
    if (flip[t]) std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);

  // Vote per piece, on the consistent mesh (whose winding number is now the better one).
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (const auto& v : mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const double probe = kProbe * std::max(1e-12f, (hi - lo).norm());
  std::vector<char> turn(pieces.size(), 0);
  {
    const WindingNumberIndex winding(mesh);
    for (size_t id = 0; id < pieces.size(); ++id) {
      const auto& facets = pieces[id];
      const size_t step = std::max<size_t>(1, facets.size() / kMaxProbes);
      double vote = 0;
      for (size_t k = 0; k < facets.size(); k += step) {
        const auto& t = mesh.triangles[facets[k]];
        const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                              c = mesh.vertices[t[2]].cast<double>();
        const Eigen::Vector3d cross = (b - a).cross(c - a);
        const double area2 = cross.norm();
        if (!(area2 > 0)) continue;
        const Eigen::Vector3d centre = (a + b + c) / 3.0, normal = cross / area2;
        // |w|: a piece turned inside out has w = -1 inside, so the magnitude is what says inside.
        const double front = std::abs(winding.windingNumber((centre + probe * normal).cast<float>()));
        const double back = std::abs(winding.windingNumber((centre - probe * normal).cast<float>()));
        vote += area2 * (back - front);  // outward: lower in front
      }
      turn[id] = vote < 0;
    }
  }
  int reversed = 0;
  for (int t = 0; t < n; ++t) {
    if (turn[piece[t]]) std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
    reversed += (flip[t] != turn[piece[t]]);
  }
  return reversed;
}

}  // namespace dtf
