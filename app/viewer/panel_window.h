// ImGui::Begin / End for the arranged panels (panel_layout.h): Begin places the window in its
// slot (fixed width, height fitted to the content up to the slot's, scrolling beyond) while the
// layout arranges, and a drag of the panel by the user stops the arranging; End tells the layout
// how tall the panel came out.
#pragma once
#include <imgui.h>

#include "app/viewer/panel_layout.h"

namespace dtf::viewer {

// As ImGui::Begin; on false the window is already ended (collapsed), as for the other panels.
bool beginPanel(PanelLayout& layout, PanelId id, const char* title, bool* open, ImGuiWindowFlags flags = 0);
// Before ImGui::End of a panel whose beginPanel returned true.
void endPanel(PanelLayout& layout, PanelId id);
// A width in pixels at UI scale 1 (--ui-scale, high-DPI) at the current scale: item widths follow
// the font, as ImGui's style does.
float uiPx(float px);

}  // namespace dtf::viewer
