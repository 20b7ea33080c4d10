#include "app/viewer/shortcuts.h"

#include <imgui.h>
#include <imgui_internal.h>

#include "app/viewer/camera_views.h"
#include "app/viewer/frame_actions.h"
#include "app/viewer/shape_actions.h"

namespace dtf::viewer {
namespace {
// GLFW key codes (the ImGui GLFW backend indexes KeysDown by them).
constexpr int kEscape = 256, kTab = 258, kPageUp = 266, kPageDown = 267, kF1 = 290, kF12 = 301, kSpace = 32;
}

const std::vector<Shortcut>& shortcuts() {
  static const std::vector<Shortcut> table = {
      {'O', "Ctrl+O", "open a frame, folder or mesh (file browser)"},
      {kPageUp, "PageUp", "previous frame"},   {kPageDown, "PageDown", "next frame"},
      {'R', "R", "reset the view"},            {'C', "C", "view from the sensor"},
      {'P', "P", "toggle the point cloud"},    {'B', "B", "toggle the boxes"},
      {'M', "M", "toggle the meshes"},         {'V', "V", "image: colour / depth"},
      {'G', "G", "toggle the grid"},           {'A', "A", "toggle the axes"},
      {'F', "F", "toggle the sensor frustum"}, {'D', "D", "detect (run the pipeline)"},
      {'E', "E", "edit the selected object's code"}, {kTab, "Tab", "scene view / shape view"},
      {kSpace, "Space", "play / pause the interpolation"}, {kF12, "F12", "save a screenshot"},
      {'Z', "Ctrl+Z", "undo a shape edit"},    {'Z', "Ctrl+Shift+Z", "redo (also Ctrl+Y)"},
      {kF1, "F1", "toggle this help"},
      {'C', "Ctrl+C", "copy the camera (JSON text)"}, {'V', "Ctrl+V", "paste a camera copied before"},
      {kEscape, "Esc", "quit"},
  };
  return table;
}

void resetView(ViewerState& state) {
  if (state.viewMode == ViewMode::Shape)
    aimShapeCamera(state);
  else
    state.camera = state.scene ? cameraForScene(*state.scene) : ViewerState::defaultCamera();
}
void snapToSensor(ViewerState& state) { state.camera.snapToSensor(1.f); }

// A text box being edited now takes the keys. Not io.WantTextInput: it lags a frame and still held
// in the frame after Enter closed the path box, which swallowed a D tapped right after Enter.
static bool editingText() {
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  return g.ActiveId != 0 && g.InputTextState.ID == g.ActiveId;
}

bool handleShortcuts(ViewerState& state, bool* helpOpen) {
  if (editingText()) return false;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  if (ImGui::IsKeyPressed(kPageUp, true)) stepFrame(state, -1);
  if (ImGui::IsKeyPressed(kPageDown, true)) stepFrame(state, +1);
  if (pressed('R')) resetView(state);
  // Ctrl+C / Ctrl+V: the camera as JSON through the clipboard (camera_views.h), not C and V.
  const bool ctrl = ImGui::GetIO().KeyCtrl;
  if (ctrl && pressed('C')) copyCameraToClipboard(state);
  if (ctrl && pressed('V')) pasteCamera(state, ImGui::GetClipboardText());
  if (pressed('C') && !ctrl) snapToSensor(state);
  if (pressed('P')) state.showPoints = !state.showPoints;
  if (pressed('B')) state.showBoxes = !state.showBoxes;
  if (pressed('M')) state.showMeshes = !state.showMeshes;
  if (pressed('V') && !ctrl)
    state.imageMode = state.imageMode == ImageMode::Color ? ImageMode::Depth : ImageMode::Color;
  if (pressed('G')) state.showGrid = !state.showGrid;
  if (pressed('A')) state.showAxes = !state.showAxes;
  if (pressed('F')) state.showSensor = !state.showSensor;
  if (pressed('D') && state.scene) state.detectRequested = true;
  if (pressed('E') && state.selectedPrediction >= 0 && editPrediction(state, state.selectedPrediction))
    state.viewMode = ViewMode::Shape;
  if (pressed(kTab)) state.viewMode = state.viewMode == ViewMode::Scene ? ViewMode::Shape : ViewMode::Scene;
  if (pressed(kSpace)) state.interpolation.playing = !state.interpolation.playing;
  if (pressed(kF12)) state.screenshotRequest = "dtf-screenshot.png";
  if (ImGui::GetIO().KeyCtrl && pressed('Z')) ImGui::GetIO().KeyShift ? state.history.redo(state) : state.history.undo(state);
  if (ImGui::GetIO().KeyCtrl && pressed('Y')) state.history.redo(state);
  if (pressed(kF1)) *helpOpen = !*helpOpen;
  return pressed(kEscape);
}

}  // namespace dtf::viewer
