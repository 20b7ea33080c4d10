// Everything the viewer's panels and its 3D view share: panels read and edit it, the scene view
// draws from it. One struct so that the UI logic can be tested without a picture.
#pragma once
#include <string>

#include "core/geometry/camera_intrinsics.h"
#include "render/orbit_camera.h"

namespace dtf::viewer {

struct ViewerState {
  render::OrbitCamera camera = defaultCamera();
  CameraIntrinsics sensor = CameraIntrinsics::camera25();  // the RGB-D camera at the world origin
  bool showGrid = true, showAxes = true, showSensor = true;
  std::string framePrefix;
  std::string status;  // one line shown in the status panel
  long frameNumber = 0;
  float frameSeconds = 0.f;

  // Orbit view of the space in front of the sensor: 1 m ahead, seen from above-left.
  static render::OrbitCamera defaultCamera() {
    render::OrbitCamera c;
    c.target = {0.f, 0.f, 1.f};
    c.distance = 2.4f;
    c.yawRadians = 0.7f;
    c.pitchRadians = 0.45f;
    return c;
  }
};

}  // namespace dtf::viewer
