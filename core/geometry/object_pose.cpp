#include "core/geometry/object_pose.h"

#include <Eigen/LU>
#include <cmath>

namespace dtf {

Eigen::Matrix4d similarityTransform(const ObjectPose& pose) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = pose.scale() * pose.R;
  m.topRightCorner<3, 1>() = pose.t;
  return m;
}

ObjectPose poseFromSimilarity(const Eigen::Matrix4d& sRT, const Eigen::Vector3d& canonicalExtents) {
  const Eigen::Matrix3d sR = sRT.topLeftCorner<3, 3>();
  const double s = std::cbrt(sR.determinant());
  ObjectPose pose;
  pose.R = sR / s;
  pose.t = sRT.topRightCorner<3, 1>();
  pose.size = s * canonicalExtents;
  return pose;
}

Eigen::Matrix3d rotationAboutY(double angleRad) {
  const double c = std::cos(angleRad), s = std::sin(angleRad);
  Eigen::Matrix3d r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}

}  // namespace dtf
