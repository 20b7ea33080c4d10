#include "core/geometry/pose_from_nocs.h"

namespace dtf {

std::optional<NocsPoseFit> poseFromNocs(const std::vector<Eigen::Vector3d>& nocs,
                                        const std::vector<Eigen::Vector3d>& camera, const RansacOptions& options,
                                        const std::optional<Eigen::Vector3d>& canonicalExtents) {
  const SimilarityFit fit = fitSimilarityRansac(nocs, camera, options);
  if (!fit.valid()) return std::nullopt;
  Eigen::Vector3d extents;
  if (canonicalExtents) {
    extents = *canonicalExtents;
  } else {
    Eigen::Vector3d halfExtent = Eigen::Vector3d::Zero();
    for (int i : fit.inliers) halfExtent = halfExtent.cwiseMax(nocs[i].cwiseAbs());
    extents = 2 * halfExtent;
  }
  if (!(extents.norm() > 0)) return std::nullopt;
  NocsPoseFit out;
  out.pose.R = fit.R;
  out.pose.t = fit.t;
  out.pose.size = fit.scale * extents / extents.norm();
  out.inlierCount = fit.inlierCount;
  return out;
}

}  // namespace dtf
