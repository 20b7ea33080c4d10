#include "app/viewer/camera_views.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>

#include "app/viewer/camera_json.h"
#include "core/common/error.h"

namespace dtf::viewer {
namespace {

void persist(ViewerState& state) {
  if (!state.persistSettings || settingsFolder().empty()) return;
  try {
    saveSettings(settingsFolder() / "settings.json", state.settings);
  } catch (const std::exception& e) {
    state.status = std::string("settings not saved: ") + e.what();
  }
}

std::vector<NamedView>::iterator findView(ViewerState& state, const std::string& name) {
  return std::find_if(state.settings.views.begin(), state.settings.views.end(),
                      [&](const NamedView& v) { return v.name == name; });
}

}  // namespace

void copyCameraToClipboard(ViewerState& state) {
  const std::string json = cameraToJson(activeCamera(state));
  ImGui::SetClipboardText(json.c_str());
  state.status = "camera copied: " + json;
}

bool pasteCamera(ViewerState& state, const char* text) {
  try {
    applyCamera(state, parseCameraJson(text ? text : "", "clipboard"));
    state.status = "camera pasted";
    return true;
  } catch (const InputError& e) {
    state.status = std::string("camera not pasted: ") + e.what();
    return false;
  }
}

bool saveNamedView(ViewerState& state, const std::string& name) {
  if (name.find_first_not_of(" \t") == std::string::npos) return false;
  const std::string json = cameraToJson(activeCamera(state));
  if (auto it = findView(state, name); it != state.settings.views.end())
    it->camera = json;
  else
    state.settings.views.push_back({name, json});
  persist(state);
  state.status = "view saved as \"" + name + "\"";
  return true;
}

bool restoreNamedView(ViewerState& state, const std::string& name) {
  auto it = findView(state, name);
  if (it == state.settings.views.end()) return false;
  try {
    applyCamera(state, parseCameraJson(it->camera, "settings view \"" + name + "\""));
    state.status = "view \"" + name + "\" restored";
  } catch (const InputError& e) {
    state.status = e.what();
    return false;
  }
  return true;
}

bool deleteNamedView(ViewerState& state, const std::string& name) {
  auto it = findView(state, name);
  if (it == state.settings.views.end()) return false;
  state.settings.views.erase(it);
  persist(state);
  state.status = "view \"" + name + "\" deleted";
  return true;
}

void drawCameraViewsMenu(ViewerState& state) {
  if (ImGui::MenuItem("Copy camera", "Ctrl+C")) copyCameraToClipboard(state);
  if (ImGui::MenuItem("Paste camera", "Ctrl+V")) pasteCamera(state, ImGui::GetClipboardText());
  if (ImGui::BeginMenu("Save view as...")) {
    static std::array<char, 64> name{};
    if (ImGui::IsWindowAppearing()) {
      std::snprintf(name.data(), name.size(), "view %zu", state.settings.views.size() + 1);
      ImGui::SetKeyboardFocusHere();
    }
    const bool enter = ImGui::InputText("##view name", name.data(), name.size(), ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button("Save") || enter) && saveNamedView(state, name.data())) ImGui::CloseCurrentPopup();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Views", !state.settings.views.empty())) {
    std::string restore, remove;
    for (const NamedView& v : state.settings.views) {
      ImGui::PushID(v.name.c_str());
      if (ImGui::SmallButton("x")) remove = v.name;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("delete this view");
      ImGui::SameLine();
      if (ImGui::MenuItem(v.name.c_str())) restore = v.name;
      ImGui::PopID();
    }
    if (!restore.empty()) restoreNamedView(state, restore);
    if (!remove.empty()) deleteNamedView(state, remove);
    ImGui::EndMenu();
  }
}

}  // namespace dtf::viewer
