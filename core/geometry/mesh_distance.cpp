#include "core/geometry/mesh_distance.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace dtf {

// Ericson, Real-Time Collision Detection, 5.1.5: by the Voronoi region of p.
Eigen::Vector3f closestPointOnTriangle(const Eigen::Vector3f& p, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                                       const Eigen::Vector3f& c) {
  const Eigen::Vector3f ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3f bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3f cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const float denom = va + vb + vc;
  if (!(std::abs(denom) > 0)) return a;  // a degenerate triangle: its first corner
  return a + ab * (vb / denom) + ac * (vc / denom);
}

MeshDistanceIndex::MeshDistanceIndex(const TriangleMesh& mesh, float cellSize) : mesh_(mesh), cell_(cellSize) {
  if (!(cellSize > 0)) throw std::invalid_argument("MeshDistanceIndex: the cell size must be positive");
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Eigen::Vector3i& t = mesh.triangles[f];
    Eigen::Vector3f lo = mesh.vertices[static_cast<size_t>(t[0])], hi = lo;
    for (int c = 1; c < 3; ++c) {
      lo = lo.cwiseMin(mesh.vertices[static_cast<size_t>(t[c])]);
      hi = hi.cwiseMax(mesh.vertices[static_cast<size_t>(t[c])]);
    }
    const Eigen::Vector3i a = cellOf(lo), b = cellOf(hi);
    for (int k = a.z(); k <= b.z(); ++k)
      for (int j = a.y(); j <= b.y(); ++j)
        for (int i = a.x(); i <= b.x(); ++i) buckets_[key(i, j, k)].push_back(static_cast<int>(f));
  }
}

int64_t MeshDistanceIndex::key(int i, int j, int k) const {
  // 21 bits a coordinate, offset so that negative cells get distinct keys.
  constexpr int64_t kOffset = 1 << 20, kMask = (1 << 21) - 1;
  return ((static_cast<int64_t>(i) + kOffset) & kMask) | (((static_cast<int64_t>(j) + kOffset) & kMask) << 21) |
         (((static_cast<int64_t>(k) + kOffset) & kMask) << 42);
}

Eigen::Vector3i MeshDistanceIndex::cellOf(const Eigen::Vector3f& p) const {
  return {static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_)),
          static_cast<int>(std::floor(p.z() / cell_))};
}

float MeshDistanceIndex::distanceWithin(const Eigen::Vector3f& p, float maxDistance) const {
  const Eigen::Vector3f r = Eigen::Vector3f::Constant(std::max(0.f, maxDistance));
  const Eigen::Vector3i a = cellOf(p - r), b = cellOf(p + r);
  float best = std::numeric_limits<float>::infinity();
  for (int k = a.z(); k <= b.z(); ++k)
    for (int j = a.y(); j <= b.y(); ++j)
      for (int i = a.x(); i <= b.x(); ++i) {
        auto it = buckets_.find(key(i, j, k));
        if (it == buckets_.end()) continue;
        for (int f : it->second) {
          const Eigen::Vector3i& t = mesh_.triangles[static_cast<size_t>(f)];
          const Eigen::Vector3f q = closestPointOnTriangle(p, mesh_.vertices[static_cast<size_t>(t[0])],
                                                           mesh_.vertices[static_cast<size_t>(t[1])],
                                                           mesh_.vertices[static_cast<size_t>(t[2])]);
          best = std::min(best, (q - p).norm());
        }
      }
  return best <= maxDistance ? best : std::numeric_limits<float>::infinity();
}

}  // namespace dtf
