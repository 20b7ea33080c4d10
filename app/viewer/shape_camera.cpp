#include "app/viewer/shape_camera.h"

#include <cmath>

namespace dtf::viewer {

Eigen::Matrix4f canonicalToWorld() {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(1, 1) = m(2, 2) = -1.f;
  return m;
}

render::OrbitCamera shapeCameraFor(Category category) {
  // The orbit camera sits at target - distance * (sin yaw cos pitch, sin pitch, cos yaw cos pitch)
  // in the world, which canonicalToWorld turns into the canonical direction
  // (-sin yaw cos pitch, sin pitch, cos yaw cos pitch): yaw in (-90, 0) degrees is in front (+z)
  // and to the right (+x), pitch > 0 above.
  float yawDeg = -35.f, pitchDeg = 25.f;
  switch (category) {
    case Category::Mug: yawDeg = -30.f; break;                    // the handle beside the cup, not behind it
    case Category::Camera: yawDeg = -40.f; break;                 // the lens and the body's side
    case Category::Laptop: yawDeg = -30.f, pitchDeg = 30.f; break;  // the screen and the keyboard
    case Category::Bowl: pitchDeg = 40.f; break;                  // into the bowl
    default: break;                                               // bottle, can: round, any side
  }
  constexpr float kRadiansPerDegree = 3.14159265f / 180.f;
  render::OrbitCamera c;
  c.target = Eigen::Vector3f::Zero();
  c.distance = 2.0f;
  c.yawRadians = yawDeg * kRadiansPerDegree;
  c.pitchRadians = pitchDeg * kRadiansPerDegree;
  return c;
}

}  // namespace dtf::viewer
