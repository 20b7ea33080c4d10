// The file browser (File > Open..., ctrl-O): a dialog drawn with ImGui over the view. The current
// folder with its breadcrumbs and Up, its sub-folders, frames grouped by prefix with a thumbnail,
// their files and size, and mesh files (folder_listing.h); places on the left (home, the working
// folder, the demo, the settings' recent paths); a path field where typing a path and Enter
// opens it as before. Double-click or Enter on an entry opens it (open_path.h): a folder is
// entered, a frame, capture or mesh opens and the dialog closes. Keyboard: Up/Down move, Enter
// opens, Backspace goes up.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "app/viewer/folder_listing.h"
#include "app/viewer/thumbnail_cache.h"
#include "app/viewer/viewer_state.h"

namespace dtf::viewer {

class FileBrowserPanel {
 public:
  // Shows `folder` (made absolute; a file's or a frame prefix's folder, with that entry
  // selected). A missing folder: the nearest existing ancestor.
  void showFolder(const std::string& folder);
  // The folder shown ("" before the first draw or showFolder).
  const std::filesystem::path& folder() const { return folder_; }
  const FolderListing& listing() const { return listing_; }
  int selected() const { return selected_; }

  void draw(ViewerState& state, bool* open);
  // Opens entry k of the listing: a folder is entered, anything else goes to openPath; true when
  // a frame or a mesh opened (the dialog then closes).
  bool activate(ViewerState& state, int k);
  // Frees the thumbnails' textures while the GL context is still current.
  void releaseTextures() { thumbnails_.clear(); }

  std::string pathInput;  // the path field's content

 private:
  void drawPlaces(ViewerState& state);
  void drawEntries(ViewerState& state, bool* open);

  std::filesystem::path folder_;
  FolderListing listing_;
  PathKind folderKind_ = PathKind::Missing;  // of folder_ itself: "Open folder" opens its frames
  int selected_ = -1;
  bool scrollToSelected_ = false;
  ThumbnailCache thumbnails_{48};
};

}  // namespace dtf::viewer
