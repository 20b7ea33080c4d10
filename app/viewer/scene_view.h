// The viewer's 3D view: mouse orbit/pan/zoom of the state's camera, and the drawing of the
// scene layers (ground grid, axes, the sensor's frustum; frames, boxes and meshes as they land).
#pragma once
#include "app/viewer/viewer_state.h"
#include "render/gpu_point_cloud.h"
#include "render/offscreen_renderer.h"

namespace dtf::viewer {

class SceneView {
 public:
  SceneView();  // needs the GL context current

  // Orbit (left drag), pan (right or middle drag), zoom (wheel) from ImGui's input, unless the
  // mouse is over an ImGui window.
  void handleInput(ViewerState& state, float focalPx) const;
  // Clears and draws every visible layer into `renderer` through the state's orbit camera.
  void draw(render::OffscreenRenderer& renderer, const ViewerState& state);

  static constexpr float kVerticalFovDegrees = 50.f;

 private:
  render::GpuLines grid_, axes_, sensor_;
};

}  // namespace dtf::viewer
