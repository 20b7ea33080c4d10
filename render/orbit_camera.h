// An orbit (turntable) camera for the 3D view: it circles `target` at `distance`, yaw about the
// world's up axis and pitch above the horizon. The world is the RGB-D camera's OpenCV frame, so
// up is -y; yaw = pitch = 0 looks along +z like the sensor itself.
#pragma once
#include <Eigen/Core>

namespace dtf::render {

class OrbitCamera {
 public:
  Eigen::Vector3f target = Eigen::Vector3f(0.f, 0.f, 1.f);
  float distance = 1.f;
  float yawRadians = 0.f;
  float pitchRadians = 0.f;  // > 0: above the target, looking down

  // Mouse-drag handlers, in pixels; focalPx converts a pan to metres at the target's depth.
  void rotate(float dxPx, float dyPx);
  void pan(float dxPx, float dyPx, float focalPx);
  void zoom(float wheelSteps);  // > 0 moves closer
  // The view of the RGB-D camera itself, looking at a point `depth` metres ahead.
  void snapToSensor(float depth);

  Eigen::Vector3f position() const;
  // Maps world points to this camera's OpenCV frame (+x right, +y down, +z forward).
  Eigen::Matrix4f worldToCamera() const;
};

}  // namespace dtf::render
