// Pose and size of an object from its NOCS coordinates and the matching camera points: the
// similarity canonical -> camera gives R, t and the scale (= box diagonal), and the inliers'
// canonical extents give the box proportions, as the NOCS data sets' ground truth was made.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/geometry/object_pose.h"
#include "core/geometry/similarity_ransac.h"

namespace dtf {

struct NocsPoseFit {
  ObjectPose pose;
  int inlierCount = 0;
};

// nocs: canonical coordinates (already centred: the NOCS value minus 0.5), camera: the same
// pixels back-projected (metres). The fitted scale is the box diagonal, so |pose.size| = scale
// always. The proportions come from canonicalExtents when given (the instance model's box, exact)
// or else from 2 * max |nocs| per axis over the inliers (the canonical frame is centred on the
// tight box; a partial view can under-estimate a hidden extent). nullopt when RANSAC finds no
// consensus.
std::optional<NocsPoseFit> poseFromNocs(const std::vector<Eigen::Vector3d>& nocs,
                                        const std::vector<Eigen::Vector3d>& camera,
                                        const RansacOptions& options = {},
                                        const std::optional<Eigen::Vector3d>& canonicalExtents = std::nullopt);

}  // namespace dtf
