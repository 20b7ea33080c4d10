// What `dtf metrics` compares: per frame, the ground-truth or predicted objects (category, pose,
// size) with the two extra facts the protocol needs, mug handle visibility and detection score.
#pragma once
#include <string>
#include <vector>

#include "core/common/category.h"
#include "core/geometry/object_pose.h"

namespace dtf {

struct EvalObject {
  Category category = Category::Bottle;
  ObjectPose pose;
  bool handleVisible = true;  // ground-truth mugs: false makes the mug y-symmetric
  double score = 1;           // predictions: detection confidence 0..1
};

struct EvalFrame {
  std::string id;
  std::vector<EvalObject> objects;
};

}  // namespace dtf
