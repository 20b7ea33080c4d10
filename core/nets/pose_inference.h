// Running a trained pose network on observed objects: each object's points are resampled to the
// network's input size and all objects of a frame go through one batched forward pass.
#pragma once
#include <torch/torch.h>

#include <Eigen/Core>
#include <vector>

#include "core/common/category.h"
#include "core/geometry/object_pose.h"
#include "core/nets/pose_network.h"

namespace dtf::nets {

struct PoseQuery {
  Category category = Category::Bottle;
  std::vector<Eigen::Vector3f> points;  // camera frame, metres (at least 1)
  std::vector<float> templateCode;      // g (empty when the network uses no codes)
  std::vector<float> deformCode;        // v
};

// One pose per query (same order). Deterministic for a given seed. Throws std::invalid_argument
// for a query without points or with codes of the wrong length.
std::vector<ObjectPose> estimatePoses(PoseNetwork& net, const std::vector<PoseQuery>& queries, uint32_t seed = 1);

}  // namespace dtf::nets
