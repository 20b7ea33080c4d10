// Camera-frame points to pixels through a pinhole camera (the inverse of backProjectDepth).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/geometry/camera_intrinsics.h"

namespace dtf {

// Projects each point (metres, OpenCV frame) to (u, v) pixels. Points with z <= 0 (behind the
// camera) get NaN pixels so the output stays aligned with the input.
std::vector<Eigen::Vector2f> projectPoints(const std::vector<Eigen::Vector3f>& points, const CameraIntrinsics& camera);

}  // namespace dtf
