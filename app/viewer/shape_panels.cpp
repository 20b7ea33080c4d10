#include "app/viewer/shape_panels.h"

#include <imgui.h>

#include <algorithm>

#include "app/viewer/export_actions.h"
#include "app/viewer/panel_window.h"
#include "app/viewer/shape_actions.h"
#include "core/common/error.h"

namespace dtf::viewer {
namespace {

// ImGui's text field edits a fixed buffer; this keeps a std::string in step with it.
bool inputText(const char* label, std::string& text) {
  char buffer[1024];
  const size_t len = std::min(text.size(), sizeof(buffer) - 1);
  std::copy_n(text.c_str(), len, buffer);
  buffer[len] = 0;
  const bool changed = ImGui::InputText(label, buffer, sizeof(buffer));
  text = buffer;
  return changed;
}

// The re-mesh time and the two speed-ups (live_shape.h) with their switches.
void meshTiming(LiveShape& shape) {
  if (shape.meshResolution() > 0) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    // Two short lines, never wrapped: a time that gains a digit must not move the panel below
    // it (the golden images hold this panel).
    ImGui::Text("mesh %d^3 in %.0f ms", shape.meshResolution(), shape.lastMeshMs());
    ImGui::Text("%zu triangles%s", shape.mesh().triangles.size(), shape.usedTemplateGrid() ? ", T from grid" : "");
    ImGui::PopStyleColor();
  }
  ImGui::Checkbox("template grid", &shape.options.templateGrid);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Read T(p + o, g) from a 128^3 grid of the template (built once per template code%s):\n"
                      "half the cost per point, interpolation error ~0.05 mesh cells.",
                      shape.lastGridMs() > 0 ? (", last build " + std::to_string(static_cast<int>(shape.lastGridMs())) + " ms").c_str() : "");
  ImGui::SameLine();
  ImGui::Checkbox("surface walk", &shape.options.walkSurface);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Finest level by following the surface: ~40%% fewer evaluations;\n"
                      "a piece not connected to the rest at that level can be missed.");
}

// Begins a panel that needs the field's weights; false (window already ended) when it is
// collapsed or, saying why, when there are no weights.
bool beginFieldWindow(PanelId id, const char* title, ViewerState& state, bool* open) {
  if (!beginPanel(state.layout, id, title, open)) return false;
  if (!state.field) {
    ImGui::TextWrapped("%s", state.fieldStatus.empty() ? "No field weights loaded." : state.fieldStatus.c_str());
    endPanel(state.layout, id);
    return false;
  }
  return true;
}

void viewToggle(ViewerState& state, ShapeSource source) {
  bool shapeView = state.viewMode == ViewMode::Shape && state.shapeSource == source;
  if (ImGui::Checkbox("Shape view (Tab)", &shapeView)) {
    state.viewMode = shapeView ? ViewMode::Shape : ViewMode::Scene;
    state.shapeSource = source;
  }
}

}  // namespace

void EditorPanel::draw(ViewerState& state, bool* open) {
  if (!beginFieldWindow(PanelId::Editor, "Latent code", state, open)) return;
  userMesh.draw(state);
  CodeEditor& e = state.editor;
  if (!e.active()) {
    ImGui::TextWrapped("Select a detected object and press Edit (or E), or start from a template:");
    // The buttons flow onto a second row when the panel is narrow.
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    for (size_t i = 0; i < kCategories.size(); ++i) {
      const std::string name = categoryName(kCategories[i]);
      const float w = ImGui::CalcTextSize(name.c_str()).x + 2 * ImGui::GetStyle().FramePadding.x;
      if (i > 0 && ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + w <= right) ImGui::SameLine();
      if (ImGui::SmallButton(name.c_str())) {
        editTemplate(state, kCategories[i]);
        state.viewMode = ViewMode::Shape;
      }
    }
    endPanel(state.layout, PanelId::Editor);
    return;
  }
  const bool onUserMesh = editorOnUserMesh(state) && state.userMesh.fitted;
  if (e.prediction() >= 0)
    ImGui::TextWrapped("Object %d (%s): its deformation code v", e.prediction(), categoryName(e.category()).c_str());
  else if (onUserMesh)
    ImGui::TextWrapped("Your mesh's code v on the %s template", categoryName(e.category()).c_str());
  else
    ImGui::TextWrapped("Free shape on the %s template", categoryName(e.category()).c_str());
  viewToggle(state, ShapeSource::Editor);
  int templ = categoryIndex(e.templateCategory());
  std::string names;
  for (Category c : kCategories) names += categoryName(c) + '\0';
  if (ImGui::Combo("template g", &templ, names.c_str())) e.setTemplateCategory(kCategories[static_cast<size_t>(templ)]);
  ImGui::Separator();
  ImGui::TextDisabled("PCA of the training codes (in std)");
  const std::vector<float> coefficients = e.coefficients();
  for (int k = 0; k < e.pca().components(); ++k) {
    float value = coefficients[static_cast<size_t>(k)];
    char label[32];
    std::snprintf(label, sizeof label, "PC %d", k + 1);
    if (ImGui::SliderFloat(label, &value, -3.f, 3.f, "%.2f")) e.setCoefficient(k, value);
    noteItem(state.uiItems, "editor.pc" + std::to_string(k + 1));
  }
  if (e.pca().components() == 0) ImGui::TextDisabled("The field has too few training codes of this category.");
  ImGui::Checkbox("raw values", &showRaw);
  if (showRaw) {
    for (int i = 0; i < static_cast<int>(e.code().size()); ++i) {
      float value = e.code()[static_cast<size_t>(i)];
      char label[32];
      std::snprintf(label, sizeof label, "v[%d]", i);
      if (ImGui::SliderFloat(label, &value, -1.f, 1.f, "%.3f")) e.setValue(i, value);
    }
  }
  if (ImGui::Button(e.prediction() >= 0 ? "Reset to the prediction" : onUserMesh ? "Reset to the fit" : "Reset to the mean")) e.reset();
  ImGui::SameLine();
  if (ImGui::Button("Close")) {
    state.editor = CodeEditor{};
    state.viewMode = ViewMode::Scene;
  }
  meshTiming(e.shape);
  endPanel(state.layout, PanelId::Editor);
}

void InterpolationPanel::draw(ViewerState& state, bool* open) {
  if (!beginFieldWindow(PanelId::Interpolation, "Interpolation", state, open)) return;
  Interpolation& in = state.interpolation;
  std::vector<CodeEndpoint> choices = endpointChoices(*state.field, state.predictions);
  if (std::optional<CodeEndpoint> mine = userMeshEndpoint(state)) choices.insert(choices.begin(), std::move(*mine));
  auto pick = [&](const char* label, int* choice, const std::string& current) {
    if (ImGui::BeginCombo(label, current.empty() ? "(choose)" : current.c_str())) {
      for (int i = 0; i < static_cast<int>(choices.size()); ++i)
        if (ImGui::Selectable(choices[static_cast<size_t>(i)].label.c_str(), *choice == i)) *choice = i;
      ImGui::EndCombo();
      return true;
    }
    return false;
  };
  const bool changedA = pick("A", &choiceA, in.ready() ? in.a().label : "");
  const bool changedB = pick("B", &choiceB, in.ready() ? in.b().label : "");
  if ((changedA || changedB) && choiceA >= 0 && choiceB >= 0 && choiceA < static_cast<int>(choices.size()) &&
      choiceB < static_cast<int>(choices.size()) &&
      (!in.ready() || in.a().label != choices[static_cast<size_t>(choiceA)].label ||
       in.b().label != choices[static_cast<size_t>(choiceB)].label)) {
    in.setEndpoints(choices[static_cast<size_t>(choiceA)], choices[static_cast<size_t>(choiceB)]);
    state.shapeSource = ShapeSource::Interpolation;
    state.viewMode = ViewMode::Shape;
    aimShapeCamera(state);
  }
  if (!in.ready()) {
    ImGui::TextWrapped("Choose two codes: templates, detected objects or the field's training instances.");
    endPanel(state.layout, PanelId::Interpolation);
    return;
  }
  viewToggle(state, ShapeSource::Interpolation);
  float t = in.t();
  if (ImGui::SliderFloat("t", &t, 0.f, 1.f, "%.2f")) in.setT(t);
  if (ImGui::Button(in.playing ? "Pause (Space)" : "Play (Space)")) in.playing = !in.playing;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(uiPx(120));
  ImGui::SliderFloat("speed", &in.speed, 0.05f, 2.f, "%.2f /s");
  ImGui::Separator();
  ImGui::TextDisabled("deformation");
  LiveShapeOptions& o = in.shape.options;
  ImGui::Checkbox("colour by template coordinate", &o.correspondenceColors);
  ImGui::Checkbox("offset glyphs p -> p + o", &o.offsets);
  ImGui::Checkbox("SDF slice", &o.slice);
  if (o.slice) ImGui::SliderFloat("slice z", &o.sliceZ, -0.5f, 0.5f, "%.2f");
  meshTiming(in.shape);
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Colours: template x, y, z + 0.5 as red, green, blue: the same part keeps its colour across shapes.");
  ImGui::PopStyleColor();
  endPanel(state.layout, PanelId::Interpolation);
}

void ExportPanel::draw(ViewerState& state, bool* open) {
  if (!beginPanel(state.layout, PanelId::Export, "Export", open)) return;
  if (state.viewMode == ViewMode::Shape) {
    ImGui::TextWrapped("The shape on screen (canonical frame).");
  } else {
    ImGui::RadioButton("all objects", &scope, 1);
    ImGui::SameLine();
    ImGui::RadioButton("selected", &scope, 0);
    ImGui::Checkbox("camera frame (at the pose)", &cameraFrame);
    ImGui::Checkbox("boxes", &boxes);
    ImGui::SameLine();
    ImGui::BeginDisabled(!cameraFrame);
    ImGui::Checkbox("point cloud", &points);
    ImGui::EndDisabled();
  }
  // Labels above their fields, which take the panel's width: beside them they were cut off.
  ImGui::TextUnformatted("Mesh file (.glb .gltf .ply .obj)");
  ImGui::SetNextItemWidth(-FLT_MIN);
  inputText("##export-path", path);
  if (ImGui::Button("Export")) {
    try {
      message = exportObjects(state, {path, scope == 1, cameraFrame, points, boxes});
    } catch (const InputError& e) {
      state.error = e.what();
      message.clear();
    }
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Screenshot (.png)");
  ImGui::SetNextItemWidth(-FLT_MIN);
  inputText("##screenshot-path", screenshot);
  if (ImGui::Button("Save screenshot (F12)")) {
    state.screenshotRequest = screenshot;
    message = "saved " + screenshot;
  }
  if (!message.empty()) ImGui::TextWrapped("%s", message.c_str());
  endPanel(state.layout, PanelId::Export);
}

}  // namespace dtf::viewer
