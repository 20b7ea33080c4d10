#include "core/geometry/box_iou.h"

#include "core/geometry/box_corners.h"
#include "core/geometry/box_intersection_volume.h"

namespace dtf {

std::optional<IouMode> iouModeFromName(const std::string& name) {
  if (name == "nocs") return IouMode::Nocs;
  if (name == "aabb") return IouMode::Aabb;
  if (name == "exact") return IouMode::Exact;
  return std::nullopt;
}

const char* iouModeName(IouMode mode) {
  switch (mode) {
    case IouMode::Nocs: return "nocs";
    case IouMode::Aabb: return "aabb";
    case IouMode::Exact: return "exact";
  }
  return "?";
}

namespace {

// IoU of two "boxes" given as per-dimension min/max vectors of any length (3 for a real box, 8
// for the NOCS variant), computed exactly as the NOCS script does.
template <int D>
double minMaxIou(const Eigen::Matrix<double, D, 1>& minA, const Eigen::Matrix<double, D, 1>& maxA,
                 const Eigen::Matrix<double, D, 1>& minB, const Eigen::Matrix<double, D, 1>& maxB) {
  const Eigen::Matrix<double, D, 1> lo = minA.cwiseMax(minB), hi = maxA.cwiseMin(maxB);
  const double intersection = (hi - lo).minCoeff() < 0 ? 0.0 : (hi - lo).prod();
  const double unionVolume = (maxA - minA).prod() + (maxB - minB).prod() - intersection;
  return unionVolume > 0 ? intersection / unionVolume : 0.0;
}

}  // namespace

double boxIou3d(const ObjectPose& a, const ObjectPose& b, IouMode mode) {
  switch (mode) {
    case IouMode::Nocs: {
      const auto ca = boxCorners(a), cb = boxCorners(b);
      // colwise = one value per corner: the reduction over the wrong axis, on purpose.
      return minMaxIou<8>(ca.colwise().minCoeff().transpose(), ca.colwise().maxCoeff().transpose(),
                          cb.colwise().minCoeff().transpose(), cb.colwise().maxCoeff().transpose());
    }
    case IouMode::Aabb: {
      const auto ca = boxCorners(a), cb = boxCorners(b);
      return minMaxIou<3>(ca.rowwise().minCoeff(), ca.rowwise().maxCoeff(), cb.rowwise().minCoeff(),
                          cb.rowwise().maxCoeff());
    }
    case IouMode::Exact: {
      const double intersection = boxIntersectionVolume(a, b);
      const double unionVolume = a.size.prod() + b.size.prod() - intersection;
      return unionVolume > 0 ? intersection / unionVolume : 0.0;
    }
  }
  return 0;
}

}  // namespace dtf
