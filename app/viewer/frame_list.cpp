#include "app/viewer/frame_list.h"

#include <algorithm>
#include <system_error>

#include "app/viewer/frame_scene.h"
#include "core/common/error.h"
#include "core/common/shipped_assets.h"
#include "core/io/frame_prefix.h"
#include "core/io/nocs_frame_reader.h"

namespace dtf::viewer {
namespace fs = std::filesystem;
namespace {

bool hasFrames(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    for (const std::string suffix : {"_color.png", "_color.jpg", "_color.jpeg"})
      if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) return true;
  }
  return false;
}

// DIR itself when it holds frames, else DIR/scenes/<split> with "test" preferred (what a user
// wants to look at), else the first split in name order.
fs::path framesFolder(const fs::path& dir) {
  if (hasFrames(dir)) return dir;
  const fs::path scenes = dir / "scenes";
  if (hasFrames(scenes / "test")) return scenes / "test";
  std::vector<fs::path> splits;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(scenes, ec))
    if (entry.is_directory() && hasFrames(entry.path())) splits.push_back(entry.path());
  // A folder of frame folders (the bundled demo: clean/, real/): the first by name.
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_directory() && hasFrames(entry.path())) splits.push_back(entry.path());
  std::sort(splits.begin(), splits.end());
  return splits.empty() ? fs::path() : splits.front();
}

}  // namespace

FrameList resolveFrameInput(const std::string& input) { return resolveFrameInput(input, viewerReadOptions()); }

FrameList captureFrameList(const CaptureSpec& spec) {
  FrameList list;
  list.read = captureReadOptions(spec, FrameAnnotations::Auto);
  list.prefixes = {capturePrefix(spec)};
  return list;
}

FrameList resolveFrameInput(const std::string& argument, const FrameReadOptions& read) {
  if (argument.empty()) throw InputError("(no path)", "nothing to open");
  std::error_code ec;
  // A frame's file (0000_color.png, as a file dialog or tab completion gives it) opens its frame.
  const std::string input = fs::is_directory(argument, ec) ? argument : framePrefixOf(argument);
  const fs::path path(input);
  FrameList list;
  list.read = read;
  list.read.colorFile.clear();
  list.read.depthFile.clear();
  if (fs::is_directory(path, ec)) {
    const fs::path folder = framesFolder(path);
    if (folder.empty())
      throw InputError(input, "no NOCS-layout frames (NNNN_color.png) here or in scenes/<split>/");
    list.prefixes = listNocsFrames(folder);
    return list;
  }
  if (!fs::exists(colorFileOf(input), ec))
    throw InputError(input, "neither a folder nor a frame prefix (" + input + "_color.png does not exist)");
  const fs::path parent = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  list.prefixes = listNocsFrames(parent);
  // listNocsFrames joins the folder and the file stem: compare by the stem so "./0001" and "0001"
  // find the same frame.
  const std::string stem = path.filename().string();
  list.index = 0;
  for (size_t i = 0; i < list.prefixes.size(); ++i)
    if (fs::path(list.prefixes[i]).filename().string() == stem) list.index = static_cast<int>(i);
  if (list.prefixes.empty()) list.prefixes.push_back(input);
  return list;
}

fs::path findDemoFolder() {
  const fs::path assets = findShippedAssets();  // found as `dtf` finds it
  std::error_code ec;
  if (assets.empty() || !fs::is_directory(assets / "demo", ec) || framesFolder(assets / "demo").empty()) return {};
  return assets / "demo";
}

}  // namespace dtf::viewer
