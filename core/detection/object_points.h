// The step between detection and pose: a frame is checked once (images of one size, some depth),
// and each detection's mask selects its valid depth pixels, back-projected to camera-frame points.
#pragma once
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "core/io/rgbd_frame.h"

namespace dtf {

// Throws InputError naming the frame's depth (or colour) file when the colour and depth images
// differ in size, the depth is missing, or every depth pixel is 0 (no reading anywhere: the
// pose step would have nothing to work on, which is an input problem, not an empty scene).
void checkFrameForPose(const RgbdFrame& frame);

// Valid depth points under the mask (CV_8UC1, non-zero = object, the frame's size; throws
// InputError otherwise), camera frame, metres.
std::vector<Eigen::Vector3f> maskedPoints(const RgbdFrame& frame, const cv::Mat& mask);

// The points of the object itself when a mask bleeds onto what lies behind or beside it (the
// detector's masks are coarse, at a quarter of the input resolution): keeps the points within
// `radius` of the cloud's component-wise median, which sits on the object when most of the mask
// does. Returns the input unchanged when fewer than `minKept` points would be left.
std::vector<Eigen::Vector3f> keepPointsNearMedian(const std::vector<Eigen::Vector3f>& points, float radius, size_t minKept);

}  // namespace dtf
