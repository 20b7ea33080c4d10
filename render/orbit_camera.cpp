#include "render/orbit_camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace dtf::render {
namespace {

constexpr float kMaxPitch = 1.55f;  // just short of straight down, where yaw degenerates
constexpr float kRadiansPerPixel = 0.008f;

Eigen::Vector3f forwardOf(float yaw, float pitch) {
  return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
}

}  // namespace

void OrbitCamera::rotate(float dxPx, float dyPx) {
  yawRadians -= dxPx * kRadiansPerPixel;
  pitchRadians = std::clamp(pitchRadians + dyPx * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(float dxPx, float dyPx, float focalPx) {
  Eigen::Matrix4f view = worldToCamera();
  Eigen::Vector3f right = view.block<1, 3>(0, 0).transpose(), down = view.block<1, 3>(1, 0).transpose();
  float metresPerPixel = distance / std::max(focalPx, 1.f);
  target -= (dxPx * right + dyPx * down) * metresPerPixel;  // the scene follows the cursor
}

void OrbitCamera::zoom(float wheelSteps) { distance = std::max(1e-3f, distance * std::pow(0.9f, wheelSteps)); }

void OrbitCamera::snapToSensor(float depth) {
  yawRadians = pitchRadians = 0.f;
  target = Eigen::Vector3f(0.f, 0.f, depth);
  distance = depth;
}

Eigen::Vector3f OrbitCamera::position() const { return target - distance * forwardOf(yawRadians, pitchRadians); }

Eigen::Matrix4f OrbitCamera::worldToCamera() const {
  const Eigen::Vector3f worldDown(0.f, 1.f, 0.f);
  Eigen::Vector3f z = forwardOf(yawRadians, pitchRadians);
  Eigen::Vector3f x = worldDown.cross(z).normalized();  // camera right
  Eigen::Vector3f y = z.cross(x);                       // camera down
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  view.block<1, 3>(0, 0) = x.transpose();
  view.block<1, 3>(1, 0) = y.transpose();
  view.block<1, 3>(2, 0) = z.transpose();
  view.block<3, 1>(0, 3) = -view.topLeftCorner<3, 3>() * position();
  return view;
}

}  // namespace dtf::render
