// Farthest-point subsampling: repeatedly takes the point farthest from those already taken, which
// covers a surface more evenly than random picks (and lowers the Chamfer floor, docs/PROTOCOL.md section 6).
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace dtf {

// Indices of `count` points of `points` (all of them, in FPS order, if count >= size). The first
// index is drawn from `seed`; ties go to the lowest index. O(size * count).
std::vector<int> farthestPointSampling(const std::vector<Eigen::Vector3f>& points, int count, uint32_t seed);

}  // namespace dtf
