// One training example of the pose regression: the observed points of one object (camera frame,
// metres) with its true pose, category and instance name (which selects the field's code v).
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/common/category.h"
#include "core/geometry/object_pose.h"

namespace dtf {

struct PoseTrainingSample {
  Category category = Category::Bottle;
  std::string instance;                 // "mug_0007"
  std::vector<Eigen::Vector3f> points;  // observed points, camera frame, metres
  ObjectPose pose;                      // true pose (object -> camera)
  bool symmetric = false;               // rotation about y undefined (bottle, bowl, can, hidden-handle mug)
  bool fromViewpointSampling = false;
};

}  // namespace dtf
