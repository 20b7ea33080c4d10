#include "app/viewer/path_kinds.h"

#include <system_error>

#include "app/viewer/frame_list.h"
#include "app/viewer/user_mesh.h"
#include "core/io/frame_prefix.h"
#include "core/io/nocs_frame_reader.h"

namespace dtf::viewer {
namespace fs = std::filesystem;

const char* pathKindName(PathKind kind) {
  switch (kind) {
    case PathKind::Missing: return "missing";
    case PathKind::Frame: return "frame";
    case PathKind::Capture: return "capture";
    case PathKind::FrameFolder: return "frame folder";
    case PathKind::DataSet: return "data set";
    case PathKind::Mesh: return "mesh";
    case PathKind::Folder: return "folder";
    case PathKind::Other: return "file";
  }
  return "file";
}

ClassifiedPath classifyPath(const fs::path& path) {
  std::error_code ec;
  const std::string text = path.string();
  if (fs::is_directory(path, ec)) {
    // The frame reader's own listing decides what a frame is (colour image present). A folder it
    // refuses (a depth image without its colour) is browsed, not opened: its listing shows the
    // frames, and opening one names the broken file.
    bool frames = false;
    try {
      frames = !listNocsFrames(path).empty();
    } catch (const std::exception&) {
      return {PathKind::Folder, text};
    }
    if (frames) return {PathKind::FrameFolder, text};
    try {
      resolveFrameInput(text);  // scenes/<split>/ or a folder of frame folders
      return {PathKind::DataSet, text};
    } catch (const std::exception&) {
      return {PathKind::Folder, text};
    }
  }
  if (fs::is_regular_file(path, ec) && isUserMeshFile(path)) return {PathKind::Mesh, text};
  // A frame's file or its bare prefix; framePrefixOf leaves anything else as it is.
  const std::string prefix = framePrefixOf(text);
  if (fs::is_regular_file(colorFileOf(prefix), ec)) {
    const bool annotated = fs::exists(prefix + "_mask.png", ec) || fs::exists(prefix + "_meta.txt", ec);
    return {annotated ? PathKind::Frame : PathKind::Capture, prefix};
  }
  if (fs::exists(path, ec)) return {PathKind::Other, text};
  return {PathKind::Missing, text};
}

}  // namespace dtf::viewer
