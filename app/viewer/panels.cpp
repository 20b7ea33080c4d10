#include "app/viewer/panels.h"

#include <imgui.h>

#include <algorithm>

#include "app/viewer/frame_actions.h"
#include "app/viewer/scene_view.h"
#include "app/viewer/shape_actions.h"
#include "app/viewer/shortcuts.h"

namespace dtf::viewer {
namespace {
// Width of the image/objects column at the right edge: 430 px, less on small windows so the 3D
// view keeps most of the screen.
float rightColumn() { return std::min(430.f, 0.36f * ImGui::GetMainViewport()->Size.x); }
}

void ScenePanel::draw(ViewerState& state, bool* open) {
  ImGui::SetNextWindowPos(ImVec2(10, 30), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(260, 0), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Scene", open)) {
    ImGui::End();
    return;
  }
  ImGui::Checkbox("Points (P)", &state.showPoints);
  ImGui::SameLine(130);
  ImGui::Checkbox("Boxes (B)", &state.showBoxes);
  ImGui::Checkbox("Meshes (M)", &state.showMeshes);
  ImGui::SameLine(130);
  ImGui::Checkbox("Grid (G)", &state.showGrid);
  ImGui::Checkbox("Axes (A)", &state.showAxes);
  ImGui::SameLine(130);
  ImGui::Checkbox("Frustum (F)", &state.showSensor);
  ImGui::SliderFloat("Point size", &state.pointSizePx, 1.f, 6.f, "%.0f px");
  ImGui::Separator();
  if (ImGui::Button("Reset view (R)")) resetView(state);
  ImGui::SameLine();
  if (ImGui::Button("Sensor view (C)")) snapToSensor(state);
  ImGui::SliderFloat("Distance", &state.camera.distance, 0.05f, 10.f, "%.2f m", ImGuiSliderFlags_Logarithmic);
  ImGui::End();
}

void FramePanel::draw(ViewerState& state, bool* open) {
  ImGui::SetNextWindowPos(ImVec2(10, 230), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(260, 0), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Frame", open)) {
    ImGui::End();
    return;
  }
  if (state.framePrefix.empty())
    ImGui::TextWrapped("No frame opened: type a frame prefix or a folder below.");
  else
    ImGui::TextWrapped("%s", state.framePrefix.c_str());
  const int n = static_cast<int>(state.frames.prefixes.size());
  ImGui::BeginDisabled(n == 0 || state.frames.index == 0);
  if (ImGui::Button("< Prev")) stepFrame(state, -1);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::Text("%d / %d", n ? state.frames.index + 1 : 0, n);
  ImGui::SameLine();
  ImGui::BeginDisabled(n == 0 || state.frames.index + 1 >= n);
  if (ImGui::Button("Next >")) stepFrame(state, +1);
  ImGui::EndDisabled();

  char buffer[1024];
  const size_t len = std::min(pathInput.size(), sizeof(buffer) - 1);
  std::copy_n(pathInput.c_str(), len, buffer);
  buffer[len] = 0;
  ImGui::SetNextItemWidth(-50);
  const bool entered = ImGui::InputTextWithHint("##path", "prefix or folder", buffer, sizeof(buffer),
                                                ImGuiInputTextFlags_EnterReturnsTrue);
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
  ImGui::Text("Frame %ld, %.1f ms", state.frameNumber, 1000.f * state.frameSeconds);
  if (!state.status.empty()) ImGui::TextWrapped("%s", state.status.c_str());
  ImGui::End();
}

void ImagePanel::draw(ViewerState& state, SceneView& scene, bool* open) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Size.x - rightColumn() - 10, 30), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Image", open, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();
    return;
  }
  int mode = static_cast<int>(state.imageMode);
  ImGui::RadioButton("Colour", &mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("Depth (V)", &mode, 1);
  state.imageMode = static_cast<ImageMode>(mode);
  ImGui::SameLine();
  ImGui::Checkbox("Masks", &state.imageMasks);
  ImGui::SameLine();
  ImGui::Checkbox("GT boxes", &state.imageBoxes);
  const ImageTexture& image = scene.frameImage(state);
  if (image.empty()) {
    ImGui::TextUnformatted("No frame.");
  } else {
    const float w = rightColumn() - 2 * ImGui::GetStyle().WindowPadding.x;
    ImGui::Image(image.imguiId(), ImVec2(w, w * image.height() / image.width()));
    if (state.imageMode == ImageMode::Depth && state.scene) {
      ImGui::Text("%.2f m", state.scene->depthMinM);
      ImGui::SameLine();
      const ImageTexture& legend = scene.depthLegend();
      ImGui::Image(legend.imguiId(), ImVec2(w - 2 * ImGui::CalcTextSize("0.00 m").x - 20, 12));
      ImGui::SameLine();
      ImGui::Text("%.2f m", state.scene->depthMaxM);
    }
  }
  ImGui::End();
}

namespace {

void groundTruthTable(ViewerState& state) {
  if (!ImGui::BeginTable("gt", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) return;
  ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed, 20);
  ImGui::TableSetupColumn("category");
  ImGui::TableSetupColumn("size (cm)");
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
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(categoryName(o.category).c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%.1f x %.1f x %.1f", 100 * o.pose.size.x(), 100 * o.pose.size.y(), 100 * o.pose.size.z());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(o.model.empty() ? "-" : o.model.c_str());
  }
  ImGui::EndTable();
}

void predictionTable(ViewerState& state) {
  if (!ImGui::BeginTable("pred", 7, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) return;
  ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed, 20);
  ImGui::TableSetupColumn("category");
  ImGui::TableSetupColumn("score");
  ImGui::TableSetupColumn("size cm");
  ImGui::TableSetupColumn("IoU");
  ImGui::TableSetupColumn("rot");
  ImGui::TableSetupColumn("trans");
  ImGui::TableHeadersRow();
  for (size_t k = 0; k < state.predictions.size(); ++k) {
    const PredictedObject& p = state.predictions[k];
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    char label[40];
    std::snprintf(label, sizeof(label), "%zu##pred", k);
    if (ImGui::Selectable(label, state.selectedPrediction == static_cast<int>(k), ImGuiSelectableFlags_SpanAllColumns))
      selectPrediction(state, state.selectedPrediction == static_cast<int>(k) ? -1 : static_cast<int>(k));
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
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Size.x - rightColumn() - 10, 440), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(rightColumn(), 0), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Objects", open)) {
    ImGui::End();
    return;
  }
  if (!state.scene) {
    ImGui::TextUnformatted("No frame.");
    ImGui::End();
    return;
  }
  // Detect.
  ImGui::BeginDisabled(busy || !state.scene);
  if (ImGui::Button(busy ? "Detecting..." : "Detect (D)")) state.detectRequested = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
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
    ImGui::SameLine();
    ImGui::Checkbox("ground truth (green)", &state.showGroundTruth);
    predictionTable(state);
  }
  if (state.scene->groundTruth.empty()) {
    ImGui::TextDisabled("This frame has no ground truth (gt.json).");
  } else if (state.predictions.empty() || ImGui::CollapsingHeader("Ground truth")) {
    ImGui::TextUnformatted("Ground truth (green boxes); click a row to select.");
    groundTruthTable(state);
  }
  ImGui::End();
}

void HelpPanel::draw(ViewerState&, bool* open) {
  ImGui::SetNextWindowPos(ImVec2(280, 30), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Help", open, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();
    return;
  }
  ImGui::TextUnformatted("Left drag      orbit\nRight drag     pan\nWheel          zoom");
  ImGui::Separator();
  for (const Shortcut& s : shortcuts()) ImGui::Text("%-14s %s", s.keys, s.action);
  ImGui::End();
}

void drawErrorPopup(ViewerState& state) {
  if (!state.error.empty() && !ImGui::IsPopupOpen("Cannot open")) ImGui::OpenPopup("Cannot open");
  ImGui::SetNextWindowSize(ImVec2(480, 0), ImGuiCond_Appearing);
  if (ImGui::BeginPopupModal("Cannot open", nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::TextWrapped("%s", state.error.c_str());
    ImGui::TextDisabled("The previous scene stays open.");
    if (ImGui::Button("OK", ImVec2(120, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter))) {
      state.error.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace dtf::viewer
