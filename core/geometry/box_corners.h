// The 8 corners of an object's tight box in the camera frame, in the corner order of the NOCS
// evaluation code (its get_3d_bbox): x signs + + - - + + - -, y signs + + + + - - - -, z signs
// + - + - + - + -. The order matters only to the "nocs" IoU mode, which mixes corners.
#pragma once
#include <Eigen/Core>

#include "core/geometry/object_pose.h"

namespace dtf {

// Returns a 3 x 8 matrix, one corner per column: R * (+-size/2) + t.
Eigen::Matrix<double, 3, 8> boxCorners(const ObjectPose& pose);

}  // namespace dtf
