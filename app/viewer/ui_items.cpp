#include "app/viewer/ui_items.h"

#include <imgui.h>

namespace dtf::viewer {

void noteItem(UiItems& items, const std::string& name) {
  const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
  items[name] = {min.x, min.y, max.x - min.x, max.y - min.y};
}

}  // namespace dtf::viewer
