#include "core/geometry/marching_cubes_cases.h"

#include <Eigen/Geometry>
#include <stdexcept>

namespace dtf {

namespace {

Eigen::Vector3d cornerPosition(int c) { return {double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1)}; }

// The lower corners of each axis' four edges, in a fixed order.
int edgeCorner(int edge) {
  const int axis = edge / 4, m = edge % 4;
  // The two bits other than `axis`, filled from m.
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  return ((m & 1) << u) | (((m >> 1) & 1) << v);
}

int edgeBetween(int c0, int c1) {
  const int diff = c0 ^ c1;
  const int axis = diff == 1 ? 0 : diff == 2 ? 1 : 2;
  const int lower = c0 < c1 ? c0 : c1;
  for (int m = 0; m < 4; ++m)
    if (edgeCorner(4 * axis + m) == lower) return 4 * axis + m;
  throw std::logic_error("marching cubes: corners are not adjacent");
}

// Bit mask of the two cube faces (bit 2 * axis + side) that contain edge e.
int edgeFaces(int e) {
  const int axis = e / 4, c = edgeCorner(e);
  int mask = 0;
  for (int other = 0; other < 3; ++other)
    if (other != axis) mask |= 1 << (2 * other + ((c >> other) & 1));
  return mask;
}

Eigen::Vector3d edgeMidpoint(int e) {
  return cornerPosition(edgeCorner(e)) + 0.5 * Eigen::Vector3d::Unit(e / 4);
}

std::vector<std::array<int, 3>> buildCase(int pattern) {
  auto inside = [&](int c) { return (pattern >> c) & 1; };
  std::array<int, 12> next;
  next.fill(-1);
  // Adds the oriented segment a -> b on a face with outward normal n, given q, a direction in
  // the face from the inside region towards the outside one: a loop runs counter-clockwise about
  // the surface normal when its segments run along q x n.
  auto addSegment = [&](int a, int b, const Eigen::Vector3d& q, const Eigen::Vector3d& n) {
    if (q.cross(n).dot(edgeMidpoint(b) - edgeMidpoint(a)) < 0) std::swap(a, b);
    if (next[a] != -1) throw std::logic_error("marching cubes: edge with two outgoing segments");
    next[a] = b;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int base = side << axis;
      const std::array<int, 4> cycle = {base, base | (1 << u), base | (1 << u) | (1 << v), base | (1 << v)};
      const Eigen::Vector3d n = (side ? 1.0 : -1.0) * Eigen::Vector3d::Unit(axis);
      std::array<int, 4> crossing;  // crossing[i]: edge cycle[i] -> cycle[i+1] changes sign
      int count = 0;
      for (int i = 0; i < 4; ++i) crossing[i] = inside(cycle[i]) != inside(cycle[(i + 1) % 4]);
      for (int i = 0; i < 4; ++i) count += crossing[i];
      if (count == 0) continue;
      auto cycleEdge = [&](int i) { return edgeBetween(cycle[i % 4], cycle[(i + 1) % 4]); };
      if (count == 2) {
        int first = -1, second = -1;
        Eigen::Vector3d in = Eigen::Vector3d::Zero(), out = Eigen::Vector3d::Zero();
        int nIn = 0, nOut = 0;
        for (int i = 0; i < 4; ++i) {
          if (crossing[i]) (first < 0 ? first : second) = i;
          if (inside(cycle[i])) in += cornerPosition(cycle[i]), ++nIn;
          else out += cornerPosition(cycle[i]), ++nOut;
        }
        addSegment(cycleEdge(first), cycleEdge(second), out / nOut - in / nIn, n);
      } else {
        // Two diagonal inside corners: cut each off separately (the inside is not connected
        // across this face).
        const Eigen::Vector3d centre = 0.5 * (cornerPosition(cycle[0]) + cornerPosition(cycle[2]));
        for (int i = 0; i < 4; ++i)
          if (inside(cycle[i])) addSegment(cycleEdge(i + 3), cycleEdge(i), centre - cornerPosition(cycle[i]), n);
      }
    }
  std::vector<std::array<int, 3>> triangles;
  std::array<bool, 12> used{};
  for (int start = 0; start < 12; ++start) {
    if (next[start] < 0 || used[start]) continue;
    std::vector<int> loop;
    for (int e = start; !used[e]; e = next[e]) {
      if (next[e] < 0) throw std::logic_error("marching cubes: open loop");
      used[e] = true;
      loop.push_back(e);
    }
    // Ear clipping that never adds a diagonal between two vertices on the same cube face: such a
    // diagonal would lie in the face, and the neighbour cube could add the same one, giving an
    // edge with four triangles (this happens on faces that carry two segments).
    while (loop.size() > 3) {
      size_t ear = loop.size();
      for (size_t i = 0; i < loop.size() && ear == loop.size(); ++i) {
        const int prev = loop[(i + loop.size() - 1) % loop.size()], after = loop[(i + 1) % loop.size()];
        if ((edgeFaces(prev) & edgeFaces(after)) == 0) ear = i;
      }
      if (ear == loop.size()) throw std::logic_error("marching cubes: loop cannot be triangulated");
      triangles.push_back({loop[(ear + loop.size() - 1) % loop.size()], loop[ear], loop[(ear + 1) % loop.size()]});
      loop.erase(loop.begin() + static_cast<long>(ear));
    }
    triangles.push_back({loop[0], loop[1], loop[2]});
  }
  return triangles;
}

}  // namespace

int marchingCubesEdgeCorner(int edge) { return edgeCorner(edge); }

const std::vector<std::array<int, 3>>& marchingCubesCase(int pattern) {
  static const std::vector<std::vector<std::array<int, 3>>> table = [] {
    std::vector<std::vector<std::array<int, 3>>> t(256);
    for (int p = 0; p < 256; ++p) t[p] = buildCase(p);
    return t;
  }();
  return table.at(pattern);
}

}  // namespace dtf
