#include "app/viewer/panel_window.h"

#include <imgui_internal.h>

namespace dtf::viewer {

float uiPx(float px) { return px * ImGui::GetFontSize() / 13.f; }  // 13: ImGui's default font size

bool beginPanel(PanelLayout& layout, PanelId id, const char* title, bool* open, ImGuiWindowFlags flags) {
  const PanelSlot s = layout.slot(id);
  // Arranged: placed every frame, 0 as the height fits it to the content (within the constraint).
  // Not arranged: the slot only where the window first appears; afterwards it stays put.
  const ImGuiCond cond = layout.arrange ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  ImGui::SetNextWindowPos(ImVec2(s.x, s.y), cond);
  ImGui::SetNextWindowSize(ImVec2(s.width, 0.f), cond);
  if (layout.arrange) {
    ImGui::SetNextWindowSizeConstraints(ImVec2(s.width, 0.f), ImVec2(s.width, s.maxHeight));
    flags |= ImGuiWindowFlags_NoResize;
  }
  const bool visible = ImGui::Begin(title, open, flags);
  // A drag on the panel itself (its title bar or background, not one of its widgets) moves it:
  // from then on the user places the panels.
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  if (layout.arrange && g.MovingWindow && g.MovingWindow->RootWindow == ImGui::GetCurrentWindow()->RootWindow &&
      ImGui::IsMouseDragging(ImGuiMouseButton_Left))
    layout.arrange = false;
  if (!visible) {
    endPanel(layout, id);
    return false;
  }
  return true;
}

void endPanel(PanelLayout& layout, PanelId id) {
  layout.placed(id, ImGui::GetWindowHeight());
  ImGui::End();
}

}  // namespace dtf::viewer
