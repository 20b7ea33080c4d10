// The Image panel's projected boxes with an estimated rotation: such rotations are orthonormal only
// to about 1e-8, and every one of the twelve edges must still be drawn.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "app/viewer/frame_images.h"
#include "core/geometry/box_corners.h"

namespace dtf::viewer {
namespace {

TEST(FrameImages, EveryBoxEdgeDrawnForANearlyOrthonormalRotation) {
  const CameraIntrinsics k{300, 300, 159.5, 119.5, 320, 240};
  ObjectPose pose;
  const Eigen::Matrix3d exact =
      Eigen::AngleAxisd(0.6, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix();
  Eigen::Matrix3d wobble;
  wobble << 0, 1, -2, 3, 0, 1, -1, 2, 0;
  pose.R = exact * (Eigen::Matrix3d::Identity() + 1e-7 * wobble);
  ASSERT_GT((pose.R.transpose() * pose.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-8);
  pose.t = {0, 0, 1.2};
  pose.size = {0.25, 0.3, 0.2};
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(0, 0, 0));
  drawProjectedBox(image, pose, k, cv::Scalar(0, 255, 0), 1, false);
  const Eigen::Matrix<double, 3, 8> c = boxCorners(pose);
  for (const auto& [i, j] : boxCornerEdges()) {
    const Eigen::Vector2d a = k.project(c.col(i)), b = k.project(c.col(j));
    const Eigen::Vector2d mid = (a + b) / 2;
    int lit = 0;
    for (int dv = -1; dv <= 1; ++dv)
      for (int du = -1; du <= 1; ++du)
        lit = std::max<int>(lit, image.at<cv::Vec3b>(static_cast<int>(std::lround(mid.y())) + dv,
                                                     static_cast<int>(std::lround(mid.x())) + du)[1]);
    EXPECT_GT(lit, 100) << "edge " << i << "-" << j << " not drawn";
  }
}

}  // namespace
}  // namespace dtf::viewer
