// Exact distance from points to a triangle mesh's surface, for queries with a bounded radius
// ("is this truth point within 1 mm of the reconstruction?"): the triangles are bucketed in a
// uniform grid, and a query looks only at the buckets its ball overlaps.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/geometry/triangle_mesh.h"

namespace dtf {

// The point of triangle (a, b, c) nearest to p.
Eigen::Vector3f closestPointOnTriangle(const Eigen::Vector3f& p, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                                       const Eigen::Vector3f& c);

class MeshDistanceIndex {
 public:
  // cellSize: bucket edge; queries with maxDistance near it are the cheap ones. Throws
  // std::invalid_argument for a non-positive cell size.
  MeshDistanceIndex(const TriangleMesh& mesh, float cellSize);
  // The distance from p to the nearest triangle when it is at most maxDistance, otherwise
  // +infinity (also for an empty mesh).
  float distanceWithin(const Eigen::Vector3f& p, float maxDistance) const;

 private:
  int64_t key(int i, int j, int k) const;
  Eigen::Vector3i cellOf(const Eigen::Vector3f& p) const;
  const TriangleMesh& mesh_;
  float cell_;
  std::unordered_map<int64_t, std::vector<int>> buckets_;
};

}  // namespace dtf
