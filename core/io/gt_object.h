// One annotated object of a frame (NNNN_gt.json), as the data generator knows it: the pose in the
// `dtf metrics` object format (core/geometry/object_pose.h) plus what ties it to the frame's other
// files (the mask's instance id, the instance's model name) and the procedural shape parameters.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "core/common/category.h"
#include "core/geometry/object_pose.h"

namespace dtf {

struct GtObject {
  Category category = Category::Bottle;
  ObjectPose pose;            // object -> camera R, t (metres), full metric box size
  bool handleVisible = true;  // mugs: whether the handle is visible (decides symmetry)
  int instanceId = -1;        // value in NNNN_mask.png and NNNN_meta.txt; -1 when not given
  std::string model;          // instance name, e.g. "mug_0007"; empty when not given
  nlohmann::json params;      // procedural shape parameters; null when not given
};

}  // namespace dtf
