#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/common/shipped_assets.h"

namespace fs = std::filesystem;
using dtf::findAssetsFrom;

namespace {
// In /tmp itself, not the suite's scratch folder: that lies inside the build folder, often inside
// the repository, whose assets/ the search (which climbs the parent folders) would find.
fs::path freshDir(const std::string& name) {
  fs::path d = fs::path("/tmp") / ("dtf_assets_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

// The build tree: build/app/dtf finds the source tree's assets/ above it, whatever the working
// folder.
TEST(ShippedAssets, FoundAboveTheExecutable) {
  const fs::path root = freshDir("build_tree");
  fs::create_directories(root / "assets" / "detector");
  fs::create_directories(root / "build" / "app");
  fs::create_directories(root / "elsewhere");
  EXPECT_EQ(findAssetsFrom(root / "build" / "app", root / "elsewhere"), root / "assets");
  fs::remove_all(root);
}

// An installed tree: P/bin/dtf reads P/share/dtf/assets, before any assets/ above the program.
TEST(ShippedAssets, InstalledLayoutComesFirst) {
  const fs::path root = freshDir("installed");
  fs::create_directories(root / "share" / "dtf" / "assets" / "field");
  fs::create_directories(root / "bin");
  fs::create_directories(root / "assets" / "demo");
  EXPECT_EQ(findAssetsFrom(root / "bin", {}), root / "share" / "dtf" / "assets");
  fs::remove_all(root);
}

// A folder named assets without any model or demo in it is somebody else's.
TEST(ShippedAssets, UnrelatedAssetsFolderIsSkipped) {
  const fs::path root = freshDir("unrelated");
  fs::create_directories(root / "prog" / "assets" / "icons");
  fs::create_directories(root / "work" / "assets" / "field");
  EXPECT_EQ(findAssetsFrom(root / "prog", root / "work"), root / "work" / "assets");
  fs::remove_all(root / "work");
  EXPECT_EQ(findAssetsFrom(root / "prog", root / "prog"), fs::path());
  fs::remove_all(root);
}
