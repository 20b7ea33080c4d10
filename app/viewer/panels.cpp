#include "app/viewer/panels.h"

#include <imgui.h>

#include "app/viewer/shortcuts.h"

namespace dtf::viewer {

void ScenePanel::draw(ViewerState& state, bool* open) {
  ImGui::SetNextWindowPos(ImVec2(10, 30), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(250, 0), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Scene", open)) {
    ImGui::End();
    return;
  }
  ImGui::Checkbox("Grid (G)", &state.showGrid);
  ImGui::Checkbox("Axes (A)", &state.showAxes);
  ImGui::Checkbox("Sensor frustum (F)", &state.showSensor);
  ImGui::Separator();
  if (ImGui::Button("Reset view (R)")) resetView(state);
  ImGui::SameLine();
  if (ImGui::Button("Sensor view (C)")) snapToSensor(state);
  ImGui::SliderFloat("Distance", &state.camera.distance, 0.05f, 10.f, "%.2f m", ImGuiSliderFlags_Logarithmic);
  ImGui::End();
}

void FramePanel::draw(ViewerState& state, bool* open) {
  ImGui::SetNextWindowPos(ImVec2(10, 200), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(250, 0), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Frame", open)) {
    ImGui::End();
    return;
  }
  if (state.framePrefix.empty())
    ImGui::TextWrapped("No frame opened (start with --frame PREFIX).");
  else
    ImGui::TextWrapped("%s", state.framePrefix.c_str());
  const CameraIntrinsics& k = state.sensor;
  ImGui::Text("Sensor %dx%d, f %.1f/%.1f", k.width, k.height, k.fx, k.fy);
  ImGui::Text("Frame %ld, %.1f ms", state.frameNumber, 1000.f * state.frameSeconds);
  if (!state.status.empty()) ImGui::TextWrapped("%s", state.status.c_str());
  ImGui::End();
}

void HelpPanel::draw(ViewerState&, bool* open) {
  ImGui::SetNextWindowPos(ImVec2(270, 30), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Help", open, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();
    return;
  }
  ImGui::TextUnformatted("Left drag      orbit\nRight drag     pan\nWheel          zoom");
  ImGui::Separator();
  for (const Shortcut& s : shortcuts()) ImGui::Text("%-14s %s", s.keys, s.action);
  ImGui::End();
}

}  // namespace dtf::viewer
