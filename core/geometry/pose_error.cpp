#include "core/geometry/pose_error.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace dtf {

double rotationErrorDeg(const Eigen::Matrix3d& r1, const Eigen::Matrix3d& r2, bool symmetric) {
  const Eigen::Matrix3d a = r1 / std::cbrt(r1.determinant());
  const Eigen::Matrix3d b = r2 / std::cbrt(r2.determinant());
  double cosine;
  if (symmetric) {
    const Eigen::Vector3d y1 = a.col(1), y2 = b.col(1);
    cosine = y1.dot(y2) / (y1.norm() * y2.norm());
  } else {
    cosine = ((a * b.transpose()).trace() - 1) / 2;
  }
  return std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / M_PI;
}

double translationErrorCm(const Eigen::Vector3d& t1, const Eigen::Vector3d& t2) { return (t1 - t2).norm() * 100.0; }

}  // namespace dtf
