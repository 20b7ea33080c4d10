// Where the shipped assets (assets/: the trained models and the demo frames) are, found the same
// way by `dtf` and `dtf-viewer` so that both run from any working folder.
#pragma once
#include <filesystem>
#include <string>

namespace dtf {

// The shipped assets folder, looked for in this order:
//   1. EXE/../share/dtf/assets   an installed tree (`cmake --install build --prefix P` puts the
//                                programs in P/bin and the assets in P/share/dtf/assets)
//   2. D/assets for D the executable's folder and up to five folders above it (the build tree:
//      build/app/dtf finds the source tree's assets/)
//   3. D/assets for D the working folder and up to five folders above it
// A candidate counts only when it holds one of detector/, field/ or demo/. Empty when none does.
// Found once per process.
std::filesystem::path findShippedAssets();

// The search of findShippedAssets() from the given folders (either may be empty), uncached: what
// the tests drive with folders of their own.
std::filesystem::path findAssetsFrom(const std::filesystem::path& executableFolder,
                                     const std::filesystem::path& workingFolder);

// ASSETS/relative in the shipped assets folder (e.g. "detector", "field/model"), the default of
// the programs' model options. When no assets folder is found: "assets/relative", which the
// reader's error then names as it stands.
std::string shippedAssetPath(const std::string& relative);

}  // namespace dtf
