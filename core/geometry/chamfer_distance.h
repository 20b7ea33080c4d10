// Chamfer distance as the shape-reconstruction protocol defines it (docs/PROTOCOL.md section 6): mean
// over each set of the SQUARED distance to the nearest point of the other set, the two means
// summed. Nearest neighbours through a k-d tree (nanoflann), so 30,000-point dense variants are
// cheap too.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace dtf {

struct ChamferResult {
  double aToB = 0;  // mean over a of the squared distance to the nearest point of b
  double bToA = 0;  // mean over b of the squared distance to the nearest point of a
  double total() const { return aToB + bToA; }
};

// Both sets non-empty (throws std::invalid_argument otherwise). Units: those of the points
// squared; the protocol reports total() x 1e3 with both sets in the canonical (diagonal 1) frame.
ChamferResult chamferDistance(const std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b);

// For each query point, the squared distance to the nearest point of `points` (non-empty).
std::vector<double> nearestSquaredDistances(const std::vector<Eigen::Vector3f>& points,
                                            const std::vector<Eigen::Vector3f>& queries);

}  // namespace dtf
