#include "app/viewer/scene_view.h"

#include <imgui.h>

#include "render/pinhole_projection.h"

namespace dtf::viewer {
namespace {

// The ground: the plane 0.5 m below the sensor (y is down), 4 m x 4 m in front of it, 10 cm cells,
// a darker line every metre.
render::GpuLines makeGrid() {
  std::vector<Eigen::Vector3f> ends, colors;
  const float y = 0.5f, half = 2.f, step = 0.1f;
  for (int i = 0; i <= 40; ++i) {
    float s = -half + i * step;
    Eigen::Vector3f c = (i % 10 == 0) ? Eigen::Vector3f(0.45f, 0.45f, 0.5f) : Eigen::Vector3f(0.3f, 0.3f, 0.34f);
    ends.insert(ends.end(), {{s, y, 0.f}, {s, y, 2 * half}, {-half, y, half + s}, {half, y, half + s}});
    colors.insert(colors.end(), {c, c, c, c});
  }
  return render::GpuLines(ends, colors);
}

render::GpuLines makeAxes() {
  const float l = 0.25f;
  return render::GpuLines({{0, 0, 0}, {l, 0, 0}, {0, 0, 0}, {0, l, 0}, {0, 0, 0}, {0, 0, l}},
                          {{0.9f, 0.2f, 0.2f}, {0.9f, 0.2f, 0.2f}, {0.2f, 0.8f, 0.2f}, {0.2f, 0.8f, 0.2f},
                           {0.25f, 0.45f, 1.f}, {0.25f, 0.45f, 1.f}});
}

// The sensor's viewing frustum to 0.3 m: its image corners back-projected.
render::GpuLines makeSensor(const CameraIntrinsics& k) {
  const float z = 0.3f;
  std::vector<Eigen::Vector3f> corners;
  for (auto [u, v] : {std::pair{-0.5, -0.5}, {k.width - 0.5, -0.5}, {k.width - 0.5, k.height - 0.5}, {-0.5, k.height - 0.5}})
    corners.push_back(k.backProject(u, v, z).cast<float>());
  std::vector<Eigen::Vector3f> ends;
  for (int i = 0; i < 4; ++i) ends.insert(ends.end(), {Eigen::Vector3f::Zero(), corners[i], corners[i], corners[(i + 1) % 4]});
  return render::GpuLines(ends);
}

}  // namespace

SceneView::SceneView() : grid_(makeGrid()), axes_(makeAxes()), sensor_(makeSensor(CameraIntrinsics::camera25())) {}

void SceneView::handleInput(ViewerState& state, float focalPx) const {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return;
  if (io.MouseDown[0]) state.camera.rotate(io.MouseDelta.x, io.MouseDelta.y);
  if (io.MouseDown[1] || io.MouseDown[2]) state.camera.pan(io.MouseDelta.x, io.MouseDelta.y, focalPx);
  if (io.MouseWheel != 0.f) state.camera.zoom(io.MouseWheel);
}

void SceneView::draw(render::OffscreenRenderer& renderer, const ViewerState& state) {
  renderer.setCamera(render::intrinsicsForFov(renderer.width(), renderer.height(), kVerticalFovDegrees), 0.01f, 50.f);
  renderer.setBackground({0.13f, 0.14f, 0.16f});
  renderer.clear();
  const Eigen::Matrix4f worldToCamera = state.camera.worldToCamera();
  if (state.showGrid) renderer.drawLines(grid_, worldToCamera, 1.f);
  if (state.showAxes) renderer.drawLines(axes_, worldToCamera, 3.f);
  if (state.showSensor) renderer.drawLines(sensor_, worldToCamera, 1.5f, -1, Eigen::Vector3f(0.95f, 0.8f, 0.3f));
}

}  // namespace dtf::viewer
