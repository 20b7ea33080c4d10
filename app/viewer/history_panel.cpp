#include "app/viewer/history_panel.h"

#include <imgui.h>

#include <algorithm>

namespace dtf::viewer {

void drawEditMenu(ViewerState& state) {
  if (!ImGui::BeginMenu("Edit")) return;
  EditHistory& h = state.history;
  const std::string undo = h.undoDepth() > 0 ? "Undo " + h.undoName() : std::string("Undo");
  const std::string redo = h.redoDepth() > 0 ? "Redo " + h.redoName() : std::string("Redo");
  if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, h.undoDepth() > 0)) h.undo(state);
  if (ImGui::MenuItem(redo.c_str(), "Ctrl+Shift+Z", false, h.redoDepth() > 0)) h.redo(state);
  ImGui::Separator();
  ImGui::MenuItem("History", nullptr, &state.historyOpen);
  ImGui::EndMenu();
}

void drawHistoryPanel(ViewerState& state) {
  if (!state.historyOpen) return;
  // Floating over the 3D view in the bottom-left corner of the band between the columns (Help
  // takes its top): looked at, then closed.
  const float width = 240.f * state.layout.scale;
  ImGui::SetNextWindowPos(ImVec2(state.layout.centreLeft(), state.layout.bottom()), ImGuiCond_FirstUseEver, ImVec2(0.f, 1.f));
  ImGui::SetNextWindowSize(ImVec2(width, 0.f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSizeConstraints(ImVec2(160.f, 0.f), ImVec2(1e6f, std::max(120.f, 0.5f * ImGui::GetMainViewport()->Size.y)));
  if (!ImGui::Begin("History", &state.historyOpen)) {
    ImGui::End();
    return;
  }
  EditHistory& h = state.history;
  ImGui::TextDisabled("%d to undo, %d to redo", h.undoDepth(), h.redoDepth());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Ctrl+Z undo, Ctrl+Shift+Z (or Ctrl+Y) redo; click an entry to go back to it");
  ImGui::Separator();
  int jump = -1;
  for (int i = 0; i < h.size(); ++i) {
    const bool undone = i > h.position();
    if (undone) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::PushID(i);
    if (ImGui::Selectable(h.name(i).c_str(), i == h.position())) jump = i;
    ImGui::PopID();
    if (undone) ImGui::PopStyleColor();
  }
  if (h.size() <= 1) ImGui::TextDisabled("No edits yet: code sliders, templates, interpolation.");
  ImGui::End();
  if (jump >= 0) h.jumpTo(state, jump);
}

}  // namespace dtf::viewer
