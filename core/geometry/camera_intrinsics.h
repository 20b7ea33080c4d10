// A pinhole camera in the plain OpenCV frame (+x right, +y down, +z forward), and the two NOCS
// presets. Pixel (u, v) has its centre at integer coordinates, as in OpenCV.
#pragma once
#include <Eigen/Core>

namespace dtf {

struct CameraIntrinsics {
  double fx = 577.5, fy = 577.5, cx = 319.5, cy = 239.5;
  int width = 640, height = 480;

  Eigen::Matrix3d K() const {
    Eigen::Matrix3d k;
    k << fx, 0, cx, 0, fy, cy, 0, 0, 1;
    return k;
  }
  // Pixel of a camera-frame point (z > 0).
  Eigen::Vector2d project(const Eigen::Vector3d& p) const { return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy}; }
  // Camera-frame point of pixel (u, v) at depth z metres.
  Eigen::Vector3d backProject(double u, double v, double z) const { return {(u - cx) * z / fx, (v - cy) * z / fy, z}; }

  // CAMERA25 (synthetic) and REAL275 intrinsics, 640x480 (docs/PROTOCOL.md section 1).
  static CameraIntrinsics camera25() { return {577.5, 577.5, 319.5, 239.5, 640, 480}; }
  static CameraIntrinsics real275() { return {591.0125, 590.16775, 322.525, 244.11084, 640, 480}; }
};

}  // namespace dtf
