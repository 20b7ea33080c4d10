#include "app/viewer/panels.h"

#include <imgui.h>

#include <algorithm>

#include "app/viewer/frame_actions.h"
#include "app/viewer/panel_window.h"
#include "app/viewer/picking.h"
#include "app/viewer/scene_view.h"
#include "app/viewer/shape_actions.h"
#include "app/viewer/shortcuts.h"
#include "app/viewer/text_fit.h"

namespace dtf::viewer {
namespace {
float textWidth(const std::string& s) { return ImGui::CalcTextSize(s.c_str()).x; }
}  // namespace

void ScenePanel::draw(ViewerState& state, bool* open) {
  if (!beginPanel(state.layout, PanelId::Scene, "Scene", open)) return;
  ImGui::Checkbox("Points (P)", &state.showPoints);
  ImGui::SameLine(uiPx(130));
  ImGui::Checkbox("Boxes (B)", &state.showBoxes);
  ImGui::Checkbox("Meshes (M)", &state.showMeshes);
  ImGui::SameLine(uiPx(130));
  ImGui::Checkbox("Grid (G)", &state.showGrid);
  ImGui::Checkbox("Axes (A)", &state.showAxes);
  ImGui::SameLine(uiPx(130));
  ImGui::Checkbox("Frustum (F)", &state.showSensor);
  ImGui::SliderFloat("Point size", &state.pointSizePx, 1.f, 6.f, "%.0f px");
  ImGui::Separator();
  if (ImGui::Button("Reset view (R)")) resetView(state);
  ImGui::SameLine();
  if (ImGui::Button("Sensor view (C)")) snapToSensor(state);
  ImGui::SliderFloat("Distance", &state.camera.distance, 0.05f, 10.f, "%.2f m", ImGuiSliderFlags_Logarithmic);
  endPanel(state.layout, PanelId::Scene);
}

void FramePanel::draw(ViewerState& state, bool* open) {
  if (!beginPanel(state.layout, PanelId::Frame, "Frame", open)) return;
  if (state.framePrefix.empty()) {
    ImGui::TextWrapped("No frame opened: type a frame prefix or a folder below.");
  } else {
    // One line: the front of a long path gives way, the frame's own name stays whole.
    const std::string shown = elidePathFront(state.framePrefix, ImGui::GetContentRegionAvail().x, textWidth);
    ImGui::TextUnformatted(shown.c_str());
    if (shown != state.framePrefix && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", state.framePrefix.c_str());
  }
  const int n = static_cast<int>(state.frames.prefixes.size());
  ImGui::BeginDisabled(n == 0 || state.frames.index == 0);
  if (ImGui::Button("< Prev")) stepFrame(state, -1);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::Text("frame %d / %d", n ? state.frames.index + 1 : 0, n);
  ImGui::SameLine();
  ImGui::BeginDisabled(n == 0 || state.frames.index + 1 >= n);
  if (ImGui::Button("Next >")) stepFrame(state, +1);
  ImGui::EndDisabled();

  char buffer[1024];
  const size_t len = std::min(pathInput.size(), sizeof(buffer) - 1);
  std::copy_n(pathInput.c_str(), len, buffer);
  buffer[len] = 0;
  ImGui::SetNextItemWidth(-uiPx(50));
  const bool entered = ImGui::InputTextWithHint("##path", "prefix or folder", buffer, sizeof(buffer),
                                                ImGuiInputTextFlags_EnterReturnsTrue);
  noteItem(state.uiItems, "frame.path");
  pathInput = buffer;
  ImGui::SameLine();
  if ((ImGui::Button("Open") || entered) && !pathInput.empty()) openInput(state, pathInput);
  if (!state.settings.recent.empty() && ImGui::TreeNode("Recent")) {
    for (const std::string& r : std::vector<std::string>(state.settings.recent))
      if (ImGui::Selectable(r.c_str())) openInput(state, r);
    ImGui::TreePop();
  }
  ImGui::Separator();
  const CameraIntrinsics& k = state.sensor;
  ImGui::Text("Sensor %dx%d, f %.1f/%.1f", k.width, k.height, k.fx, k.fy);
  // The render loop's timing, worded so that it cannot be read as the data frame above.
  if (state.timedFrames)
    ImGui::TextDisabled("render %.1f ms", 1000.f * state.frameSeconds);
  else
    ImGui::TextDisabled("render: headless, fixed steps");
  if (!state.status.empty()) ImGui::TextWrapped("%s", state.status.c_str());
  endPanel(state.layout, PanelId::Frame);
}

void ImagePanel::draw(ViewerState& state, SceneView& scene, bool* open) {
  const PanelSlot slot = state.layout.slot(PanelId::Image);
  if (!beginPanel(state.layout, PanelId::Image, "Image", open)) return;
  int mode = static_cast<int>(state.imageMode);
  ImGui::RadioButton("Colour", &mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("Depth (V)", &mode, 1);
  state.imageMode = static_cast<ImageMode>(mode);
  ImGui::SameLine();
  ImGui::Checkbox("Masks", &state.imageMasks);
  ImGui::SameLine();
  ImGui::Checkbox("Boxes", &state.imageBoxes);
  const ImageTexture& image = scene.frameImage(state);
  if (image.empty()) {
    ImGui::TextUnformatted("No frame.");
  } else {
    // As wide as the panel, unless the column is short: then as tall as it leaves room for
    // (title bar, this row, the depth legend's row, paddings), so the panels below still fit.
    const ImGuiStyle& style = ImGui::GetStyle();
    const float aspect = static_cast<float>(image.width()) / static_cast<float>(image.height());
    float w = ImGui::GetContentRegionAvail().x;
    if (state.layout.arrange) {
      const float chrome = ImGui::GetFrameHeight() + 2 * style.WindowPadding.y + 2 * ImGui::GetFrameHeightWithSpacing() + style.ItemSpacing.y;
      w = std::max(32.f, std::min(w, (slot.maxHeight - chrome) * aspect));
    }
    ImGui::Image(image.imguiId(), ImVec2(w, w / aspect));
    pickInImagePanel(state, image.width(), image.height());  // a click selects the object there
    if (state.imageMode == ImageMode::Depth && state.scene) {
      ImGui::Text("%.2f m", state.scene->depthMinM);
      ImGui::SameLine();
      const ImageTexture& legend = scene.depthLegend();
      ImGui::Image(legend.imguiId(), ImVec2(w - 2 * ImGui::CalcTextSize("0.00 m").x - 20, 12));
      ImGui::SameLine();
      ImGui::Text("%.2f m", state.scene->depthMaxM);
    }
  }
  endPanel(state.layout, PanelId::Image);
}

namespace {

// Columns as wide as their contents and headers (columns of equal width cut the headers on a
// narrow panel) and the table no wider than its columns, so a row reads across at any width.
constexpr ImGuiTableFlags kTableFlags =
    ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_NoHostExtendX;

void groundTruthTable(ViewerState& state) {
  if (!ImGui::BeginTable("gt", 4, kTableFlags)) return;
  ImGui::TableSetupColumn("#");
  ImGui::TableSetupColumn("category");
  ImGui::TableSetupColumn("size cm");
  ImGui::TableSetupColumn("model");
  ImGui::TableHeadersRow();
  const auto& objects = state.scene->groundTruth;
  for (size_t k = 0; k < objects.size(); ++k) {
    const SceneObject& o = objects[k];
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    char label[40];
    std::snprintf(label, sizeof(label), "%zu##gt", k);
    if (ImGui::Selectable(label, state.selected == static_cast<int>(k), ImGuiSelectableFlags_SpanAllColumns))
      selectObject(state, state.selected == static_cast<int>(k) ? -1 : static_cast<int>(k));
    noteItem(state.uiItems, "objects.truth" + std::to_string(k));
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(categoryName(o.category).c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%.0fx%.0fx%.0f", 100 * o.pose.size.x(), 100 * o.pose.size.y(), 100 * o.pose.size.z());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(o.model.empty() ? "-" : o.model.c_str());
  }
  ImGui::EndTable();
}

void predictionTable(ViewerState& state) {
  if (!ImGui::BeginTable("pred", 7, kTableFlags)) return;
  ImGui::TableSetupColumn("#");
  ImGui::TableSetupColumn("category");
  ImGui::TableSetupColumn("score");
  ImGui::TableSetupColumn("size cm");
  ImGui::TableSetupColumn("IoU");
  ImGui::TableSetupColumn("rot");
  ImGui::TableSetupColumn("trans");
  ImGui::TableHeadersRow();
  for (size_t k = 0; k < state.predictions.size(); ++k) {
    if (!predictionShown(state, k)) continue;
    const PredictedObject& p = state.predictions[k];
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    char label[40];
    std::snprintf(label, sizeof(label), "%zu##pred", k);
    if (ImGui::Selectable(label, state.selectedPrediction == static_cast<int>(k), ImGuiSelectableFlags_SpanAllColumns))
      selectPrediction(state, state.selectedPrediction == static_cast<int>(k) ? -1 : static_cast<int>(k));
    noteItem(state.uiItems, "objects.prediction" + std::to_string(k));
    ImGui::TableNextColumn();
    if (p.category == p.detectedCategory) {
      ImGui::TextUnformatted(categoryName(p.category).c_str());
    } else {
      // Renamed by the point classifier or the category check: say from what.
      ImGui::Text("%s*", categoryName(p.category).c_str());
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the detector said %s; renamed from the shape of its points",
                          categoryName(p.detectedCategory).c_str());
    }
    ImGui::TableNextColumn();
    // Greyed when the score is near zero: an object the points barely support.
    if (p.score < 0.05f)
      ImGui::TextDisabled("%.2f", p.score);
    else
      ImGui::Text("%.2f", p.score);
    // A low score is the detector's doubt or the point classifier's: say whose.
    if (ImGui::IsItemHovered()) {
      if (p.pointProbability >= 0)
        ImGui::SetTooltip("detector %.2f x point classifier %.2f (distractor %.2f)", p.detectorScore, p.pointProbability,
                          p.distractorProbability);
      else
        ImGui::SetTooltip("detector %.2f", p.detectorScore);
    }
    ImGui::TableNextColumn();
    ImGui::Text("%.0fx%.0fx%.0f", 100 * p.pose.size.x(), 100 * p.pose.size.y(), 100 * p.pose.size.z());
    if (p.groundTruth >= 0) {
      ImGui::TableNextColumn();
      ImGui::Text("%.2f", p.iou);
      ImGui::TableNextColumn();
      ImGui::Text("%.0f deg", p.rotationErrorDeg);
      ImGui::TableNextColumn();
      ImGui::Text("%.1f cm", p.translationErrorCm);
    } else {
      for (int c = 0; c < 3; ++c) {
        ImGui::TableNextColumn();
        ImGui::TextDisabled("-");
      }
    }
  }
  ImGui::EndTable();
}

}  // namespace

void ObjectsPanel::draw(ViewerState& state, bool* open) {
  if (!beginPanel(state.layout, PanelId::Objects, "Objects", open)) return;
  if (!state.scene) {
    ImGui::TextUnformatted("No frame.");
    endPanel(state.layout, PanelId::Objects);
    return;
  }
  // Detect.
  ImGui::BeginDisabled(busy || !state.scene);
  if (ImGui::Button(busy ? "Detecting..." : "Detect (D)")) state.detectRequested = true;
  noteItem(state.uiItems, "objects.detect");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::SetNextItemWidth(uiPx(90));
  ImGui::SliderInt("refine", &state.refineIterations, 0, 3);
  ImGui::SameLine();
  ImGui::BeginDisabled(state.selectedPrediction < 0);
  if (ImGui::Button("Edit (E)")) editPrediction(state, state.selectedPrediction), state.viewMode = ViewMode::Shape;
  ImGui::EndDisabled();
  if (busy)
    ImGui::TextDisabled("%s ...", progress.c_str());
  else if (!state.detectStatus.empty())
    ImGui::TextWrapped("%s", state.detectStatus.c_str());
  if (!state.predictions.empty()) {
    ImGui::Checkbox("detections (red)", &state.showPredictions);
    if (!state.scene->groundTruth.empty()) {
      ImGui::SameLine();
      ImGui::Checkbox("ground truth (green)", &state.showGroundTruth);
    }
    // Near-zero scores are objects the points barely support: listed only on request.
    ImGui::SetNextItemWidth(uiPx(80));
    if (ImGui::SliderFloat("hide scores below", &state.minListedScore, 0.f, 0.5f, "%.2f")) ++state.predictionsVersion;
    if (const int hidden = hiddenPredictions(state); hidden > 0) {
      ImGui::SameLine();
      ImGui::TextDisabled("(%d hidden)", hidden);
    }
    predictionTable(state);
  }
  // Detections without a pose (too few depth points under the mask): listed, not silently lost.
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
  for (const std::string& line : state.leftOutDetections) ImGui::TextWrapped("no pose: %s", line.c_str());
  ImGui::PopStyleColor();
  // The shape view is about one shape: the frame's truth would only be in the way.
  if (state.viewMode == ViewMode::Scene) {
    if (state.scene->groundTruth.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
      ImGui::TextWrapped("No ground truth for this frame (no gt.json): nothing to compare detections with.");
      ImGui::PopStyleColor();
    } else if (state.predictions.empty() || ImGui::CollapsingHeader("Ground truth")) {
      ImGui::TextWrapped("Ground truth (green boxes); click a row to select.");
      groundTruthTable(state);
    }
  }
  endPanel(state.layout, PanelId::Objects);
}

void HelpPanel::draw(ViewerState& state, bool* open) {
  // Over the 3D view between the columns: a key list looked at and closed again (F1).
  ImGui::SetNextWindowPos(ImVec2(state.layout.centreLeft(), state.layout.top()), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Help", open, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();
    return;
  }
  ImGui::TextUnformatted(
      "Click          select the object under the pointer (3D view or image)\nDouble-click   focus the camera on it\n"
      "Left drag      orbit\nRight drag     pan\nWheel          zoom\nDrop a file    open a frame, folder or mesh");
  ImGui::Separator();
  for (const Shortcut& s : shortcuts()) ImGui::Text("%-14s %s", s.keys, s.action);
  ImGui::End();
}

void drawErrorPopup(ViewerState& state) {
  if (!state.error.empty() && !ImGui::IsPopupOpen("Cannot open")) ImGui::OpenPopup("Cannot open");
  ImGui::SetNextWindowSize(ImVec2(uiPx(480), 0), ImGuiCond_Appearing);
  if (ImGui::BeginPopupModal("Cannot open", nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::TextWrapped("%s", state.error.c_str());
    ImGui::TextDisabled("The previous scene stays open.");
    if (ImGui::Button("OK", ImVec2(uiPx(120), 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter))) {
      state.error.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace dtf::viewer
