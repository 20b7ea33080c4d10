// Opening anything in the viewer: what a path is (path_kinds.h), a folder as the file browser
// lists it (folder_listing.h), opening a path or a drop by its kind (open_path.h), and the
// browser panel's navigation (file_browser.h), on a temporary folder made from the demo frames.
// The browser's picture is a golden image of the real program (tests/cli_viewer_browser.cmake).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/viewer/file_browser.h"
#include "app/viewer/folder_listing.h"
#include "app/viewer/open_path.h"
#include "app/viewer/path_kinds.h"

namespace dtf::viewer {
namespace {
namespace fs = std::filesystem;

const fs::path kDemo = fs::path(DTF_SOURCE_DIR) / "assets/demo/clean";

void copyFrameFiles(const fs::path& to, const std::string& frame, std::initializer_list<const char*> suffixes,
                    const std::string& as = "") {
  fs::create_directories(to);
  for (const char* s : suffixes) fs::copy_file(kDemo / (frame + s), to / ((as.empty() ? frame : as) + s));
}

// ROOT/ 0000 (annotated frame), 0001 (bare capture), intrinsics.json, mug_scan.ply, notes.txt,
// .hidden, frames/ (a folder of frames), set/scenes/test/ (a data set root), empty/ (a folder
// without frames), broken/0002_depth.png (a depth image without its colour: not a frame).
fs::path makeFixture(const std::string& name) {
  const fs::path root = fs::temp_directory_path() / ("dtf_browser_" + std::to_string(::getpid())) / name;
  fs::remove_all(root);
  const std::initializer_list<const char*> all = {"_color.png", "_depth.png", "_mask.png", "_coord.png", "_meta.txt", "_gt.json"};
  copyFrameFiles(root, "0000", all);
  copyFrameFiles(root, "0001", {"_color.png", "_depth.png"});
  copyFrameFiles(root / "broken", "0002", {"_depth.png"});
  fs::copy_file(kDemo / "intrinsics.json", root / "intrinsics.json");
  fs::copy_file(fs::path(DTF_SOURCE_DIR) / "assets/demo/instances/test/mug_8000.ply", root / "mug_scan.ply");
  std::ofstream(root / "notes.txt") << "not a frame\n";
  std::ofstream(root / ".hidden") << "left out\n";
  copyFrameFiles(root / "frames", "0000", all);
  fs::copy_file(kDemo / "intrinsics.json", root / "frames/intrinsics.json");
  copyFrameFiles(root / "set/scenes/test", "0000", all);
  fs::copy_file(kDemo / "intrinsics.json", root / "set/scenes/test/intrinsics.json");
  fs::create_directories(root / "empty");
  return root;
}

TEST(PathKinds, ClassifiesFramesCapturesFoldersDataSetsAndMeshes) {
  const fs::path root = makeFixture("kinds");
  const std::string frame = (root / "0000").string(), capture = (root / "0001").string();
  struct Case {
    fs::path path;
    PathKind kind;
    std::string open;
  };
  const std::vector<Case> cases = {
      {root / "0000", PathKind::Frame, frame},
      {root / "0000_color.png", PathKind::Frame, frame},
      {root / "0000_meta.txt", PathKind::Frame, frame},
      {root / "0001", PathKind::Capture, capture},
      {root / "0001_depth.png", PathKind::Capture, capture},
      {root / "frames", PathKind::FrameFolder, (root / "frames").string()},
      {root / "set", PathKind::DataSet, (root / "set").string()},
      {root / "empty", PathKind::Folder, (root / "empty").string()},
      {root / "mug_scan.ply", PathKind::Mesh, (root / "mug_scan.ply").string()},
      {root / "notes.txt", PathKind::Other, (root / "notes.txt").string()},
      {root / "broken/0002_depth.png", PathKind::Other, (root / "broken/0002_depth.png").string()},
      // The frame reader refuses its listing: browsed, not opened.
      {root / "broken", PathKind::Folder, (root / "broken").string()},
      {root / "nowhere", PathKind::Missing, (root / "nowhere").string()},
  };
  for (const Case& c : cases) {
    const ClassifiedPath got = classifyPath(c.path);
    EXPECT_EQ(pathKindName(got.kind), std::string(pathKindName(c.kind))) << c.path;
    EXPECT_EQ(got.open, c.open) << c.path;
  }
  // The fixture's root holds frames itself.
  EXPECT_EQ(classifyPath(root).kind, PathKind::FrameFolder);
}

TEST(FolderListing, GroupsFramesByPrefixAfterFoldersAndBeforeMeshes) {
  const fs::path root = makeFixture("listing");
  const FolderListing listing = listFolder(root);
  EXPECT_EQ(listing.error, "");
  std::vector<std::string> names;
  for (const BrowserEntry& e : listing.entries) names.push_back(e.name);
  EXPECT_EQ(names, (std::vector<std::string>{"broken", "empty", "frames", "set", "0000", "0001", "mug_scan.ply"}));
  ASSERT_EQ(listing.entries.size(), 7u);
  const BrowserEntry& frame = listing.entries[4];
  EXPECT_EQ(frame.kind, PathKind::Frame);
  EXPECT_EQ(frame.open, (root / "0000").string());
  EXPECT_EQ(frame.parts, "color depth mask coord meta gt");
  EXPECT_EQ(frame.colorFile, (root / "0000_color.png").string());
  std::uintmax_t bytes = 0;
  for (const char* s : {"_color.png", "_depth.png", "_mask.png", "_coord.png", "_meta.txt", "_gt.json"})
    bytes += fs::file_size(root / ("0000" + std::string(s)));
  EXPECT_EQ(frame.bytes, bytes);
  EXPECT_EQ(listing.entries[5].kind, PathKind::Capture);
  EXPECT_EQ(listing.entries[5].parts, "color depth");
  EXPECT_EQ(listing.entries[6].kind, PathKind::Mesh);
  EXPECT_EQ(listing.entries[6].bytes, fs::file_size(root / "mug_scan.ply"));
  EXPECT_EQ(listing.entries[1].kind, PathKind::Folder);
  EXPECT_EQ(listing.entries[2].kind, PathKind::FrameFolder);
  EXPECT_EQ(listing.entries[3].kind, PathKind::DataSet);
  EXPECT_EQ(listing.otherFiles, 1);  // notes.txt; .hidden is not counted
  EXPECT_TRUE(listing.intrinsics);
  // A depth image without its colour is no frame of the listing either.
  const FolderListing broken = listFolder(root / "broken");
  EXPECT_TRUE(broken.entries.empty());
  EXPECT_EQ(broken.otherFiles, 1);

  const FolderListing missing = listFolder(root / "nowhere");
  EXPECT_TRUE(missing.entries.empty());
  EXPECT_NE(missing.error.find((root / "nowhere").string() + ": cannot list the folder"), std::string::npos) << missing.error;
}

TEST(FolderListing, BreadcrumbsAndSizes) {
  const auto crumbs = breadcrumbs("/work/data/x/");
  ASSERT_EQ(crumbs.size(), 4u);
  EXPECT_EQ(crumbs[0].first, "/");
  EXPECT_EQ(crumbs[1].first, "work");
  EXPECT_EQ(crumbs[3].first, "x");
  EXPECT_EQ(crumbs[3].second, fs::path("/work/data/x"));
  EXPECT_EQ(crumbs[1].second, fs::path("/work"));
  EXPECT_EQ(formatBytes(512), "512 B");
  EXPECT_EQ(formatBytes(1536), "1.5 KB");
  EXPECT_EQ(formatBytes(3u * 1024 * 1024 + 104858), "3.1 MB");
}

TEST(OpenPath, OpensByKindAndNamesWhatItCannotOpen) {
  const fs::path root = makeFixture("open");
  {
    ViewerState state;
    ASSERT_EQ(openPath(state, (root / "0000_coord.png").string()), OpenOutcome::Opened) << state.error;
    EXPECT_EQ(state.framePrefix, (root / "0000").string());
    EXPECT_EQ(state.frames.prefixes.size(), 2u);  // 0000 and the capture 0001 beside it
    EXPECT_FALSE(state.scene->groundTruth.empty());
  }
  {
    ViewerState state;
    EXPECT_EQ(openPath(state, (root / "set").string()), OpenOutcome::Opened) << state.error;
    EXPECT_EQ(state.framePrefix, (root / "set/scenes/test/0000").string());
  }
  {
    ViewerState state;
    EXPECT_EQ(openPath(state, (root / "empty").string()), OpenOutcome::Browse);
    EXPECT_EQ(state.error, "");
    EXPECT_EQ(openPath(state, (root / "notes.txt").string()), OpenOutcome::Failed);
    EXPECT_NE(state.error.find((root / "notes.txt").string() + ": neither a frame"), std::string::npos) << state.error;
    EXPECT_EQ(openPath(state, (root / "nowhere").string()), OpenOutcome::Failed);
    EXPECT_NE(state.error.find((root / "nowhere").string() + ": no such file or folder"), std::string::npos) << state.error;
    EXPECT_EQ(openPath(state, (root / "broken").string()), OpenOutcome::Browse);
    EXPECT_FALSE(state.scene);  // nothing opened
  }
  {
    // A mesh opens as the user's mesh of the shape view (user_mesh.h).
    ViewerState state;
    EXPECT_EQ(openPath(state, (root / "mug_scan.ply").string()), OpenOutcome::Opened) << state.error;
    EXPECT_EQ(state.userMesh.file, (root / "mug_scan.ply").string());
    EXPECT_FALSE(state.scene);
  }
}

TEST(OpenPath, DropOpensTheFirstPathThatOpens) {
  const fs::path root = makeFixture("drop");
  const std::string missing = (root / "nowhere").string(), frame = (root / "0001_color.png").string();
  {
    ViewerState state;
    std::string folder;
    EXPECT_EQ(openDroppedPaths(state, {missing, frame}, &folder), OpenOutcome::Opened);
    EXPECT_EQ(state.error, "");
    EXPECT_EQ(state.framePrefix, (root / "0001").string());
    EXPECT_NE(state.status.find("2 paths dropped; opened " + frame + ", not " + missing), std::string::npos) << state.status;
    EXPECT_EQ(folder, "");
  }
  {
    ViewerState state;
    std::string folder;
    EXPECT_EQ(openDroppedPaths(state, {(root / "empty").string()}, &folder), OpenOutcome::Browse);
    EXPECT_EQ(folder, (root / "empty").string());
  }
  {
    // None opens: the first one's reason shows.
    ViewerState state;
    EXPECT_EQ(openDroppedPaths(state, {missing, (root / "notes.txt").string()}, nullptr), OpenOutcome::Failed);
    EXPECT_NE(state.error.find(missing + ": no such file or folder"), std::string::npos) << state.error;
  }
}

TEST(FileBrowser, NavigatesSelectsAndOpens) {
  const fs::path root = makeFixture("browser");
  FileBrowserPanel browser;
  // A frame's file shows its folder with the frame selected.
  browser.showFolder((root / "0001_depth.png").string());
  EXPECT_EQ(browser.folder(), root);
  ASSERT_GE(browser.selected(), 0);
  EXPECT_EQ(browser.listing().entries[browser.selected()].name, "0001");
  EXPECT_EQ(browser.pathInput, root.string());
  // A missing path shows its nearest folder.
  browser.showFolder((root / "empty/gone/deeper").string());
  EXPECT_EQ(browser.folder(), root / "empty");
  EXPECT_EQ(browser.selected(), -1);

  ViewerState state;
  browser.showFolder(root.string());
  const auto index = [&](const std::string& name) {
    for (size_t i = 0; i < browser.listing().entries.size(); ++i)
      if (browser.listing().entries[i].name == name) return static_cast<int>(i);
    return -1;
  };
  // Folders are entered, whatever they hold.
  EXPECT_FALSE(browser.activate(state, index("frames")));
  EXPECT_EQ(browser.folder(), root / "frames");
  EXPECT_FALSE(state.scene);
  // A frame opens.
  EXPECT_TRUE(browser.activate(state, index("0000")));
  EXPECT_EQ(state.framePrefix, (root / "frames/0000").string());
  EXPECT_FALSE(browser.activate(state, 99));
}

}  // namespace
}  // namespace dtf::viewer
