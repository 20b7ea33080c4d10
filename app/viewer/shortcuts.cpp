#include "app/viewer/shortcuts.h"

#include <imgui.h>

namespace dtf::viewer {
namespace {
constexpr int kEscape = 256, kF1 = 290;  // GLFW_KEY_ESCAPE, GLFW_KEY_F1
}

const std::vector<Shortcut>& shortcuts() {
  static const std::vector<Shortcut> table = {
      {'R', "R", "reset the view"},          {'C', "C", "view from the sensor"},
      {'G', "G", "toggle the grid"},         {'A', "A", "toggle the axes"},
      {'F', "F", "toggle the sensor frustum"}, {kF1, "F1", "toggle this help"},
      {kEscape, "Esc", "quit"},
  };
  return table;
}

void resetView(ViewerState& state) { state.camera = ViewerState::defaultCamera(); }
void snapToSensor(ViewerState& state) { state.camera.snapToSensor(1.f); }

bool handleShortcuts(ViewerState& state, bool* helpOpen) {
  if (ImGui::GetIO().WantTextInput) return false;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  if (pressed('R')) resetView(state);
  if (pressed('C')) snapToSensor(state);
  if (pressed('G')) state.showGrid = !state.showGrid;
  if (pressed('A')) state.showAxes = !state.showAxes;
  if (pressed('F')) state.showSensor = !state.showSensor;
  if (pressed(kF1)) *helpOpen = !*helpOpen;
  return pressed(kEscape);
}

}  // namespace dtf::viewer
