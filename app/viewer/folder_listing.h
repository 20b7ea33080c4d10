// One folder as the file browser shows it: sub-folders (marked when they hold frames or are a
// data set root), frames grouped by prefix (NNNN_color.png + _depth.png + maybe _mask.png,
// _coord.png, _meta.txt, _gt.json), mesh files, and how many other files it leaves out. CPU only:
// the tests check it on a temporary folder, the panel (file_browser.h) draws it.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "app/viewer/path_kinds.h"

namespace dtf::viewer {

struct BrowserEntry {
  std::string name;            // as listed: a folder's or mesh's file name, a frame's prefix name
  std::string open;            // what openPath (open_path.h) gets: the folder, the frame's prefix, the mesh
  PathKind kind = PathKind::Other;
  std::uintmax_t bytes = 0;    // a file's size; a frame's, all of its files'; folders: 0
  std::string parts;           // a frame's files by their suffix, e.g. "color depth mask meta"
  std::string colorFile;       // a frame's colour image (its thumbnail), else empty
};

struct FolderListing {
  std::filesystem::path folder;
  std::vector<BrowserEntry> entries;  // folders, then frames, then meshes; each by name
  int otherFiles = 0;                 // files that are none of these (not listed)
  bool intrinsics = false;            // intrinsics.json is there (the frames' camera)
  std::string error;                  // the folder could not be read ("" when it could)
};

// Never throws: an unreadable folder gives an empty listing with `error` naming it. Hidden
// entries (".name") are left out.
FolderListing listFolder(const std::filesystem::path& folder);

// The folder's ancestors and itself, root first, each with the name its breadcrumb shows:
// "/work/data/x" -> ("/", "/"), ("work", "/work"), ("data", "/work/data"), ("x", "/work/data/x").
std::vector<std::pair<std::string, std::filesystem::path>> breadcrumbs(const std::filesystem::path& folder);

// "512 B", "14.2 KB", "3.1 MB", "1.0 GB" (1024 steps).
std::string formatBytes(std::uintmax_t bytes);

}  // namespace dtf::viewer
