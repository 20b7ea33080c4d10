#include "core/data/scene_camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace dtf {

SceneView lookAtView(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const CameraIntrinsics& intrinsics) {
  SceneView view;
  const Eigen::Vector3d z = (target - eye).normalized();
  // Camera +x (right) is forward x up; +y (down) completes the right-handed frame.
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitY());
  if (x.norm() < 1e-9) x = Eigen::Vector3d::UnitX();  // looking straight down: any right works
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  view.worldToCameraR.row(0) = x.transpose();
  view.worldToCameraR.row(1) = y.transpose();
  view.worldToCameraR.row(2) = z.transpose();
  view.worldToCameraT = -view.worldToCameraR * eye;
  view.intrinsics = intrinsics;
  return view;
}

SceneView sampleSceneView(double layoutRadiusM, const SceneCameraOptions& o, Rng& rng) {
  const double elevation = rng.uniform(o.minElevationDeg, o.maxElevationDeg);
  const double azimuth = rng.uniform(0.0, 360.0);
  const double lo = std::max(o.minDistanceM, o.layoutRadiusFactor * layoutRadiusM);
  const double hi = std::max(o.maxDistanceM, lo + 0.1);
  const double distance = rng.uniform(lo, hi);
  const Eigen::Vector3d target(rng.normal(0.0, o.lookAtJitterM), o.lookAtHeightM, rng.normal(0.0, o.lookAtJitterM));
  const double e = elevation * M_PI / 180.0, a = azimuth * M_PI / 180.0;
  const Eigen::Vector3d eye = target + distance * Eigen::Vector3d(std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a));
  SceneView view = lookAtView(eye, target, o.intrinsics);
  view.elevationDeg = elevation;
  view.azimuthDeg = azimuth;
  view.distanceM = distance;
  return view;
}

}  // namespace dtf
