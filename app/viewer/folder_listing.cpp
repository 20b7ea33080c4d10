#include "app/viewer/folder_listing.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <system_error>

#include "app/viewer/user_mesh.h"
#include "core/io/frame_prefix.h"

namespace dtf::viewer {
namespace fs = std::filesystem;

namespace {

// The order the frame's files are named in its "parts" (the reader's order of importance).
constexpr const char* kPartOrder[] = {"color", "depth", "mask", "coord", "meta", "gt"};

// "_color.jpg" -> "color", "_meta.txt" -> "meta".
std::string partName(const std::string& suffix) {
  const size_t dot = suffix.find('.');
  return suffix.substr(1, dot == std::string::npos ? std::string::npos : dot - 1);
}

struct FrameFiles {
  std::vector<std::string> parts;
  std::uintmax_t bytes = 0;
  std::string colorFile;
};

}  // namespace

std::string formatBytes(std::uintmax_t bytes) {
  if (bytes < 1024) return std::to_string(bytes) + " B";
  const char* units[] = {"KB", "MB", "GB", "TB"};
  double value = static_cast<double>(bytes) / 1024.0;
  int unit = 0;
  while (value >= 1024.0 && unit < 3) {
    value /= 1024.0;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %s", value, units[unit]);
  return text;
}

std::vector<std::pair<std::string, fs::path>> breadcrumbs(const fs::path& folder) {
  std::vector<std::pair<std::string, fs::path>> crumbs;
  fs::path so_far;
  for (const fs::path& part : folder.lexically_normal()) {
    if (part.empty()) continue;  // the trailing "" of "/a/b/"
    so_far /= part;
    crumbs.emplace_back(part.string(), so_far);
  }
  return crumbs;
}

FolderListing listFolder(const fs::path& folder) {
  FolderListing listing;
  listing.folder = folder;
  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  if (ec) {
    listing.error = folder.string() + ": cannot list the folder: " + ec.message();
    return listing;
  }
  std::vector<BrowserEntry> folders, frames, meshes;
  std::map<std::string, FrameFiles> groups;  // by prefix name
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const fs::path path = it->path();
    const std::string name = path.filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code entryError;
    if (it->is_directory(entryError)) {
      BrowserEntry e;
      e.name = name;
      e.open = path.string();
      e.kind = classifyPath(path).kind;
      folders.push_back(std::move(e));
      continue;
    }
    const std::uintmax_t size = it->is_regular_file(entryError) ? it->file_size(entryError) : 0;
    if (isUserMeshFile(path)) {
      BrowserEntry e;
      e.name = name;
      e.open = path.string();
      e.kind = PathKind::Mesh;
      e.bytes = size;
      meshes.push_back(std::move(e));
      continue;
    }
    if (name == "intrinsics.json") {
      listing.intrinsics = true;
      continue;
    }
    const std::string prefix = framePrefixOf(name);
    if (prefix == name) {
      ++listing.otherFiles;
      continue;
    }
    FrameFiles& g = groups[prefix];
    const std::string part = partName(name.substr(prefix.size()));
    g.parts.push_back(part);
    g.bytes += size;
    if (part == "color") g.colorFile = path.string();
  }
  if (ec && listing.error.empty()) listing.error = folder.string() + ": cannot list the folder: " + ec.message();
  for (auto& [prefix, g] : groups) {
    if (g.colorFile.empty()) {  // no colour image: not a frame the reader opens
      listing.otherFiles += static_cast<int>(g.parts.size());
      continue;
    }
    BrowserEntry e;
    e.name = prefix;
    e.open = (folder / prefix).string();
    const bool annotated =
        std::find(g.parts.begin(), g.parts.end(), "mask") != g.parts.end() ||
        std::find(g.parts.begin(), g.parts.end(), "meta") != g.parts.end();
    e.kind = annotated ? PathKind::Frame : PathKind::Capture;
    e.bytes = g.bytes;
    for (const char* p : kPartOrder)
      if (std::find(g.parts.begin(), g.parts.end(), p) != g.parts.end()) e.parts += (e.parts.empty() ? "" : " ") + std::string(p);
    e.colorFile = g.colorFile;
    frames.push_back(std::move(e));
  }
  auto byName = [](const BrowserEntry& a, const BrowserEntry& b) { return a.name < b.name; };
  std::sort(folders.begin(), folders.end(), byName);
  std::sort(meshes.begin(), meshes.end(), byName);  // frames come sorted from the map
  listing.entries = std::move(folders);
  listing.entries.insert(listing.entries.end(), frames.begin(), frames.end());
  listing.entries.insert(listing.entries.end(), meshes.begin(), meshes.end());
  return listing;
}

}  // namespace dtf::viewer
