#include "app/viewer/viewer_settings.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"

namespace dtf::viewer {
namespace fs = std::filesystem;

void ViewerSettings::addRecent(const std::string& path) {
  recent.erase(std::remove(recent.begin(), recent.end(), path), recent.end());
  recent.insert(recent.begin(), path);
  if (recent.size() > kMaxRecent) recent.resize(kMaxRecent);
}

fs::path settingsFolder() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return fs::path(xdg) / "dtf-viewer";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".config" / "dtf-viewer";
  return {};
}

ViewerSettings loadSettings(const fs::path& file) {
  ViewerSettings s;
  std::ifstream in(file);
  if (!in) return s;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const auto& r : j.value("recent", nlohmann::json::array()))
      if (r.is_string() && s.recent.size() < ViewerSettings::kMaxRecent) s.recent.push_back(r.get<std::string>());
    // A view that is not {"name": text, "camera": object} is left out (re-saved without it).
    for (const auto& v : j.value("views", nlohmann::json::array()))
      if (v.is_object() && v.value("name", nlohmann::json()).is_string() && v.value("camera", nlohmann::json()).is_object())
        s.views.push_back({v["name"].get<std::string>(), v["camera"].dump()});
  } catch (const std::exception&) {
    // A corrupt settings file is replaced on the next save.
  }
  return s;
}

void saveSettings(const fs::path& file, const ViewerSettings& s) {
  fs::create_directories(file.parent_path());
  nlohmann::json views = nlohmann::json::array();
  for (const NamedView& v : s.views) views.push_back({{"name", v.name}, {"camera", nlohmann::json::parse(v.camera, nullptr, false)}});
  writeBytesAtomically(file, nlohmann::json{{"recent", s.recent}, {"views", views}}.dump(2) + "\n");
}

}  // namespace dtf::viewer
