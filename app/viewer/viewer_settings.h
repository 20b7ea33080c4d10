// What the viewer remembers between runs: the recently opened paths, in
// $XDG_CONFIG_HOME/dtf-viewer/settings.json (else ~/.config/dtf-viewer/), next to ImGui's window
// layout (imgui.ini). Headless runs neither read nor write it, so pictures never depend on it.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace dtf::viewer {

// A camera view kept under a name (View > Save view as...): `camera` is camera_json.h's text.
struct NamedView {
  std::string name, camera;
};

struct ViewerSettings {
  std::vector<std::string> recent;  // most recent first
  static constexpr size_t kMaxRecent = 10;
  // Named camera views, in the order saved ("views" in the file; older files have none).
  std::vector<NamedView> views;

  // Moves `path` to the front (no duplicates), keeping at most kMaxRecent.
  void addRecent(const std::string& path);
};

std::filesystem::path settingsFolder();  // empty when neither XDG_CONFIG_HOME nor HOME is set
// A missing or unreadable file gives the defaults (settings are a convenience, never an error).
ViewerSettings loadSettings(const std::filesystem::path& file);
// Atomic write (writeFileAtomically); creates the folder.
void saveSettings(const std::filesystem::path& file, const ViewerSettings& settings);

}  // namespace dtf::viewer
