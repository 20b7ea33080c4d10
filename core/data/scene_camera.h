// Where the camera of a scene view stands: on a hemisphere above the table, looking at the table
// centre (with a small jitter), no roll, as the CAMERA25 renders. The ranges are:
//   elevation 20-70 degrees above the table plane, azimuth 0-360 degrees,
//   distance 0.45-1.0 m from the look-at point, raised to 2 x the layout radius when larger
//   (so that even a spread-out layout of six objects mostly fits the 45-degree vertical field),
//   look-at point: table centre + N(0, 3 cm) in x and z, 4 cm above the table,
//   intrinsics: CAMERA25 (640 x 480, f 577.5) unless given.
#pragma once
#include <Eigen/Core>

#include "core/data/random.h"
#include "core/geometry/camera_intrinsics.h"

namespace dtf {

struct SceneCameraOptions {
  double minElevationDeg = 20.0, maxElevationDeg = 70.0;
  double minDistanceM = 0.45, maxDistanceM = 1.0;
  double layoutRadiusFactor = 2.0;
  double lookAtJitterM = 0.03, lookAtHeightM = 0.04;
  CameraIntrinsics intrinsics = CameraIntrinsics::camera25();
};

// A camera: world -> camera (OpenCV frame: +x right, +y down, +z forward) and its intrinsics.
struct SceneView {
  Eigen::Matrix3d worldToCameraR = Eigen::Matrix3d::Identity();
  Eigen::Vector3d worldToCameraT = Eigen::Vector3d::Zero();
  CameraIntrinsics intrinsics;
  double elevationDeg = 0, azimuthDeg = 0, distanceM = 0;

  Eigen::Vector3d cameraCentreWorld() const { return -worldToCameraR.transpose() * worldToCameraT; }
};

// The OpenCV camera at `eye` looking at `target` with world +y as up (no roll).
SceneView lookAtView(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const CameraIntrinsics& intrinsics);

// A random view of a layout of the given radius (layoutRadiusM).
SceneView sampleSceneView(double layoutRadiusM, const SceneCameraOptions& options, Rng& rng);

}  // namespace dtf
