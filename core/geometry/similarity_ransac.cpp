#include "core/geometry/similarity_ransac.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <random>

namespace dtf {

namespace {

SimilarityFit fitSubset(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                        const std::vector<int>& idx) {
  SimilarityFit fit;
  if (idx.size() < 3) return fit;
  Eigen::Matrix3Xd a(3, idx.size()), b(3, idx.size());
  for (size_t i = 0; i < idx.size(); ++i) {
    a.col(i) = src[idx[i]];
    b.col(i) = dst[idx[i]];
  }
  // Degenerate (collinear or coincident) samples give a rank-deficient covariance; reject them.
  const Eigen::Vector3d mean = a.rowwise().mean();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd((a.colwise() - mean) * (a.colwise() - mean).transpose());
  if (svd.singularValues()(1) <= 1e-12 * std::max(1.0, svd.singularValues()(0))) return fit;
  const Eigen::Matrix4d m = Eigen::umeyama(a, b, true);
  const Eigen::Matrix3d sR = m.topLeftCorner<3, 3>();
  fit.scale = std::cbrt(sR.determinant());
  if (!(fit.scale > 0)) return fit;
  fit.R = sR / fit.scale;
  fit.t = m.topRightCorner<3, 1>();
  return fit;
}

void countInliers(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst, double threshold,
                  SimilarityFit& fit) {
  fit.inliers.clear();
  const Eigen::Matrix3d sR = fit.scale * fit.R;
  for (size_t i = 0; i < src.size(); ++i)
    if ((sR * src[i] + fit.t - dst[i]).norm() < threshold) fit.inliers.push_back(static_cast<int>(i));
  fit.inlierCount = static_cast<int>(fit.inliers.size());
}

}  // namespace

SimilarityFit fitSimilarity(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst) {
  if (src.size() != dst.size()) return {};
  std::vector<int> all(src.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  SimilarityFit fit = fitSubset(src, dst, all);
  if (fit.scale > 0 && src.size() >= 3) {
    fit.inliers = all;
    fit.inlierCount = static_cast<int>(all.size());
  }
  return fit;
}

SimilarityFit fitSimilarityRansac(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                                  const RansacOptions& options) {
  SimilarityFit best;
  if (src.size() != dst.size() || src.size() < 4) return best;
  std::mt19937 rng(options.seed);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(src.size()) - 1);
  std::vector<int> sample(4);
  for (int it = 0; it < options.iterations; ++it) {
    for (int k = 0; k < 4; ++k) {
      // Draw without repetition so that the minimal sample really has 4 points.
      int i;
      do i = pick(rng);
      while (std::find(sample.begin(), sample.begin() + k, i) != sample.begin() + k);
      sample[k] = i;
    }
    SimilarityFit fit = fitSubset(src, dst, sample);
    if (!(fit.scale > 0)) continue;
    countInliers(src, dst, options.inlierThreshold, fit);
    if (fit.inlierCount > best.inlierCount) best = std::move(fit);
  }
  if (best.inlierCount < 4) return {};
  SimilarityFit refit = fitSubset(src, dst, best.inliers);
  if (!(refit.scale > 0)) return best;
  countInliers(src, dst, options.inlierThreshold, refit);
  // The refit minimises squared error, which can lose a few borderline inliers; keep the better.
  return refit.inlierCount >= best.inlierCount ? refit : best;
}

}  // namespace dtf
