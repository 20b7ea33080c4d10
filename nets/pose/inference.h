// Running a trained pose network on observed objects: each object's points are resampled to the
// network's input size and all objects of a frame go through one batched forward pass.
#pragma once
#include <torch/torch.h>

#include <Eigen/Core>
#include <vector>

#include "core/common/category.h"
#include "core/geometry/object_pose.h"
#include "nets/pose/network.h"

namespace dtf::nets {

struct PoseQuery {
  Category category = Category::Bottle;
  std::vector<Eigen::Vector3f> points;  // camera frame, metres (at least 1)
  std::vector<float> templateCode;      // g (empty when the network uses no codes)
  std::vector<float> deformCode;        // v
};

// One pose per query (same order). Deterministic for a given seed; each object's draws depend
// on its own points only (cloudSeed), not on the other queries. Throws std::invalid_argument for
// a query without points or with codes of the wrong length, or for subsets < 1.
//
// subsets > 1: the network reads that many random subsets of each object's points (one batch)
// and the estimates are combined: the medoid rotation and the means of the estimates within
// 15 degrees of it. One subset's estimate varies a lot with the draw; four cut that spread and
// raised the mean, at four times the pose network's time (docs/HISTORY.md).
std::vector<ObjectPose> estimatePoses(PoseNetwork& net, const std::vector<PoseQuery>& queries, uint32_t seed = 1,
                                      int subsets = 1);

// One pose from several estimates of the same object: the medoid rotation (the one nearest the
// others in total angle; for categories symmetric about y, the angle between y axes), and the
// means of the estimates within 15 degrees of it: translation, size and, for the others, the
// rotation (chordal mean, projected back onto the rotations). A wrong mode in a few estimates
// (a heading turned half round) then neither wins nor drags the mean. Throws on none.
ObjectPose combinePoseEstimates(const std::vector<ObjectPose>& estimates, Category category);

}  // namespace dtf::nets
