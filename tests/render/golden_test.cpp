// Golden-image tests of fixed scenes (tolerances in golden_image.h). Pictures are small (160x120,
// ImGui 320x240) to keep the repository small.
#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>

#include "gl_test_context.h"
#include "golden_image.h"
#include "render/imgui_layer.h"
#include "render/offscreen_renderer.h"
#include "test_scenes.h"

namespace dtf::render {
namespace {

using test::icosphere;
using test::pose;

CameraIntrinsics smallCamera(int width = 160, int height = 120) {
  return {1.2 * width, 1.2 * width, (width - 1) / 2.0, (height - 1) / 2.0, width, height};
}

TEST(Golden, LitColouredMesh) {
  DTF_REQUIRE_GL();
  OffscreenRenderer renderer(160, 120);
  renderer.setCamera(smallCamera(), 0.05f, 10.f);
  renderer.setBackground({0.15f, 0.15f, 0.18f});
  renderer.clear();
  GpuMesh sphere(icosphere(3));
  renderer.drawMesh(sphere, pose({0.4f, 0.8f, 0.f}, {-0.09f, 0.f, 1.f}, 0.12f), 1);
  // A box beside it, four vertices per face and no normals given: the derived ones are flat.
  TriangleMesh box;
  for (int axis = 0; axis < 3; ++axis)
    for (float side : {-0.5f, 0.5f}) {
      int base = static_cast<int>(box.vertices.size());
      Eigen::Vector3f n = Eigen::Vector3f::Unit(axis) * side, a = Eigen::Vector3f::Unit((axis + 1) % 3) * 0.5f,
                      b = Eigen::Vector3f::Unit((axis + 2) % 3) * 0.5f;
      box.vertices.insert(box.vertices.end(), {n - a - b, n + a - b, n + a + b, n - a + b});
      box.triangles.push_back({base, base + 1, base + 2});
      box.triangles.push_back({base, base + 2, base + 3});
    }
  GpuMesh gpuBox(box);
  MeshStyle orange;
  orange.color = Eigen::Vector3f(0.9f, 0.55f, 0.2f);
  renderer.drawMesh(gpuBox, pose({0.5f, 0.6f, 0.2f}, {0.1f, 0.01f, 1.05f}, 0.13f), 2, orange);
  test::expectMatchesGolden(renderer.readColor(), "lit_mesh");
}

TEST(Golden, ColouredPointCloud) {
  DTF_REQUIRE_GL();
  OffscreenRenderer renderer(160, 120);
  renderer.setCamera(smallCamera(), 0.05f, 10.f);
  renderer.setBackground({1.f, 1.f, 1.f});
  renderer.clear();
  // A Fibonacci sphere (golden-angle spiral), coloured by height, in three point sizes.
  PointCloud cloud;
  for (int i = 0; i < 600; ++i) {
    float t = i / 599.f, theta = 2.39996323f * i, phi = std::acos(1.f - 2.f * t);
    Eigen::Vector3f p(std::sin(phi) * std::cos(theta), std::cos(phi), std::sin(phi) * std::sin(theta));
    cloud.points.push_back(p * 0.1f);
    cloud.colors.push_back({t, 0.3f, 1.f - t});
  }
  GpuPointCloud gpu(cloud);
  renderer.drawPoints(gpu, pose({0.f, 0.f, 0.f}, {-0.16f, 0.f, 1.f}), 1.f);
  renderer.drawPoints(gpu, pose({0.f, 0.f, 0.f}, {0.f, 0.f, 1.f}), 2.f);
  renderer.drawPoints(gpu, pose({0.f, 0.f, 0.f}, {0.16f, 0.f, 1.f}), 4.f);
  test::expectMatchesGolden(renderer.readColor(), "point_cloud");
}

TEST(Golden, BoxLines) {
  DTF_REQUIRE_GL();
  OffscreenRenderer renderer(160, 120);
  renderer.setCamera(smallCamera(), 0.05f, 10.f);
  renderer.setBackground({1.f, 1.f, 1.f});
  renderer.clear();
  renderer.drawBoxLines(pose({0.3f, 0.5f, 0.f}, {-0.1f, 0.f, 1.f}), {0.12f, 0.1f, 0.15f}, {0.85f, 0.1f, 0.1f}, 1.f);
  renderer.drawBoxLines(pose({0.1f, -0.7f, 0.3f}, {0.1f, 0.02f, 1.1f}), {0.15f, 0.12f, 0.1f}, {0.1f, 0.6f, 0.15f}, 3.f);
  // Axes in their own colours (per-endpoint colours).
  GpuLines axes({{0, 0, 0}, {0.05f, 0, 0}, {0, 0, 0}, {0, 0.05f, 0}, {0, 0, 0}, {0, 0, 0.05f}},
                {{1, 0, 0}, {1, 0, 0}, {0, 0.7f, 0}, {0, 0.7f, 0}, {0, 0, 1}, {0, 0, 1}});
  renderer.drawLines(axes, pose({0.2f, 0.4f, 0.f}, {0.f, -0.07f, 0.9f}), 2.f);
  test::expectMatchesGolden(renderer.readColor(), "box_lines");
}

TEST(Golden, ImGuiWindowOverAScene) {
  DTF_REQUIRE_GL();
  OffscreenRenderer renderer(320, 240);
  renderer.setCamera(smallCamera(320, 240), 0.05f, 10.f);
  renderer.setBackground({0.2f, 0.22f, 0.25f});
  GpuMesh sphere(icosphere(3));
  ImGuiLayer imgui;
  float value = 0.25f;
  bool flag = true;
  // Auto-sized windows settle on the second frame: draw three, keep the last.
  for (int frame = 0; frame < 3; ++frame) {
    renderer.clear();
    renderer.drawMesh(sphere, pose({0.f, 0.5f, 0.f}, {0.08f, 0.f, 1.f}, 0.15f), 1);
    imgui.newFrame(renderer.width(), renderer.height(), 1.f / 30.f);
    ImGui::SetNextWindowPos(ImVec2(8, 8));
    ImGui::SetNextWindowSize(ImVec2(210, 112));
    ImGui::Begin("Golden panel");
    ImGui::Text("Frame %d", 7);
    ImGui::SliderFloat("value", &value, 0.f, 1.f);
    ImGui::Checkbox("flag", &flag);
    ImGui::Button("Button");
    ImGui::End();
    renderer.bindColorOnly();
    imgui.render();
  }
  test::expectMatchesGolden(renderer.readColor(), "imgui_window");
}

}  // namespace
}  // namespace dtf::render
