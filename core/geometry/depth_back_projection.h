// Depth image to camera-frame points (plain OpenCV frame: x = (u - cx) z / fx, y = (v - cy) z / fy;
// no NOCS-style negation), the first step of every pose estimate from RGB-D.
#pragma once
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry/camera_intrinsics.h"

namespace dtf {

// Back-projects every valid pixel of a depth image.
//   depth   H x W, CV_16UC1 in millimetres (0 = no reading) or CV_32FC1 in metres (0, negative
//           or non-finite = no reading)
//   camera  intrinsics; their width/height are not checked against the image
//   mask    empty (all pixels), or H x W CV_8UC1 where non-zero selects a pixel
//   pixels  optional output: the (u, v) = (column, row) of each returned point, same order
// Returns the points in metres, in row-major pixel order. Throws std::invalid_argument for an
// unsupported depth type or a mask of another size/type.
std::vector<Eigen::Vector3f> backProjectDepth(const cv::Mat& depth, const CameraIntrinsics& camera,
                                              const cv::Mat& mask = cv::Mat(),
                                              std::vector<Eigen::Vector2i>* pixels = nullptr);

}  // namespace dtf
