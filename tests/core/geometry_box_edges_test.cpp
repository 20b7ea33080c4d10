// The box's edge list: twelve distinct corner pairs, each one box extent long along one object axis.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <set>

#include "core/geometry/box_corners.h"

namespace dtf {
namespace {

TEST(GeometryBoxEdges, TwelveEdgesEachAlongOneAxis) {
  ObjectPose pose;
  pose.R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.t = {0.1, -0.2, 1.5};
  pose.size = {0.3, 0.5, 0.7};
  const Eigen::Matrix<double, 3, 8> c = boxCorners(pose);
  std::set<std::pair<int, int>> seen;
  int perAxis[3] = {0, 0, 0};
  for (const auto& [i, j] : boxCornerEdges()) {
    ASSERT_LT(i, j);
    EXPECT_TRUE(seen.insert({i, j}).second) << i << "-" << j;
    const Eigen::Vector3d inObject = pose.R.transpose() * (c.col(j) - c.col(i));
    int axis = -1;
    for (int a = 0; a < 3; ++a)
      if (std::abs(inObject[a]) > 1e-9) {
        EXPECT_EQ(axis, -1) << "edge " << i << "-" << j << " leaves more than one axis";
        axis = a;
      }
    ASSERT_GE(axis, 0);
    EXPECT_NEAR(std::abs(inObject[axis]), pose.size[axis], 1e-12);
    ++perAxis[axis];
  }
  EXPECT_EQ(seen.size(), 12u);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(perAxis[a], 4) << "axis " << a;
}

}  // namespace
}  // namespace dtf
