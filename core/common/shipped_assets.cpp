#include "core/common/shipped_assets.h"

#include <system_error>
#include <vector>

namespace dtf {
namespace fs = std::filesystem;

namespace {

bool looksLikeAssets(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  for (const char* entry : {"detector", "field", "demo"})
    if (fs::is_directory(dir / entry, ec)) return true;
  return false;
}

// D/assets for D = start and up to five folders above it.
fs::path searchUpwards(fs::path dir) {
  for (int up = 0; up < 6 && !dir.empty(); ++up) {
    if (looksLikeAssets(dir / "assets")) return dir / "assets";
    if (dir == dir.parent_path()) break;
    dir = dir.parent_path();
  }
  return {};
}

}  // namespace

fs::path findAssetsFrom(const fs::path& executableFolder, const fs::path& workingFolder) {
  if (!executableFolder.empty()) {
    const fs::path installed = executableFolder.parent_path() / "share" / "dtf" / "assets";
    if (looksLikeAssets(installed)) return installed;
    if (fs::path found = searchUpwards(executableFolder); !found.empty()) return found;
  }
  if (!workingFolder.empty()) return searchUpwards(workingFolder);
  return {};
}

fs::path findShippedAssets() {
  static const fs::path found = [] {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    const fs::path exeFolder = ec ? fs::path() : exe.parent_path();
    const fs::path working = fs::current_path(ec);
    return findAssetsFrom(exeFolder, ec ? fs::path() : working);
  }();
  return found;
}

std::string shippedAssetPath(const std::string& relative) {
  const fs::path assets = findShippedAssets();
  return ((assets.empty() ? fs::path("assets") : assets) / relative).lexically_normal().string();
}

}  // namespace dtf
