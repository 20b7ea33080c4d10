// The 2D pictures of a frame the image panel shows, made on the CPU with OpenCV: depth
// colour-mapped over a metre range, instance masks tinted over the colour image, and 3D boxes
// projected through the frame's camera.
#pragma once
#include <opencv2/core.hpp>

#include "core/geometry/camera_intrinsics.h"
#include "core/geometry/object_pose.h"

namespace dtf::viewer {

// BGR picture of depthMm (CV_16UC1) with OpenCV's TURBO map from minM (blue) to maxM (red);
// pixels without a reading are black, readings outside the range clamp to its ends.
cv::Mat colorizeDepth(const cv::Mat& depthMm, float minM, float maxM);

// A horizontal TURBO colour bar (the depth legend), width x height, BGR.
cv::Mat depthLegend(int width, int height);

// The colour image with each instance of `mask` (255 = background) tinted by a distinct colour.
cv::Mat overlayMasks(const cv::Mat& colorBgr, const cv::Mat& mask, float alpha = 0.45f);

// Distinct colour (BGR) for instance id k.
cv::Scalar instanceColor(int k);

// Draws the 12 edges of the pose's box and its three axes (x red, y green, z blue; half the box
// extents long) projected through `camera`; edges behind the camera are skipped.
void drawProjectedBox(cv::Mat& imageBgr, const ObjectPose& pose, const CameraIntrinsics& camera,
                      const cv::Scalar& colorBgr, int thickness = 2, bool axes = true);

}  // namespace dtf::viewer
