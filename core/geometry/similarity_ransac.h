// A similarity (scale, rotation, translation) fitted to 3D correspondences: Umeyama's closed form
// inside a RANSAC loop, because NOCS maps and depth carry outliers at object borders. This is how a
// pose and size are recovered from a NOCS coordinate map and a depth image.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace dtf {

struct SimilarityFit {
  double scale = 1;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  int inlierCount = 0;           // correspondences with |scale R src + t - dst| < threshold
  std::vector<int> inliers;      // their indices
  bool valid() const { return inlierCount > 0; }
};

struct RansacOptions {
  double inlierThreshold = 0.01;  // in dst units (metres for camera points)
  int iterations = 200;
  uint32_t seed = 1;
};

// Least-squares similarity dst ~ scale * R * src + t (Umeyama 1991; Eigen::umeyama), over all pairs.
// src, dst: same length >= 3, not all collinear. Returns an invalid fit otherwise.
SimilarityFit fitSimilarity(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst);

// RANSAC over minimal 4-point samples (seeded: same input + options -> same result), then a final
// Umeyama refit on the best consensus set. Returns an invalid fit when fewer than 4 pairs are given
// or no sample yields 4 inliers.
SimilarityFit fitSimilarityRansac(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                                  const RansacOptions& options = {});

}  // namespace dtf
