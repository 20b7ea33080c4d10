// The 8 corners of an object's tight box in the camera frame, in the corner order of the NOCS
// evaluation code (its get_3d_bbox): x signs + + - - + + - -, y signs + + + + - - - -, z signs
// + - + - + - + -. The order matters only to the "nocs" IoU mode, which mixes corners.
#pragma once
#include <Eigen/Core>
#include <array>

#include "core/geometry/object_pose.h"

namespace dtf {

// Returns a 3 x 8 matrix, one corner per column: R * (+-size/2) + t.
Eigen::Matrix<double, 3, 8> boxCorners(const ObjectPose& pose);

// The 12 edges of that box as pairs of corner indices. In the order above, index bit 0 is the z
// sign, bit 1 the x sign and bit 2 the y sign, so an edge joins two indices one bit apart. Drawing
// code takes its edges from here, never from comparing corner coordinates: a rotation that is
// orthonormal only to 1e-8 (any estimated one) breaks every floating-point test of "same side".
const std::array<std::array<int, 2>, 12>& boxCornerEdges();

}  // namespace dtf
