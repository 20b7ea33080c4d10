// What a path the user hands the viewer is (a dropped file, a browser entry, a typed path), so
// that one place decides how it opens: frames and folders of frames through openInput
// (frame_actions.h), meshes in the shape view, other folders in the file browser. Pure logic on
// the file system, no ImGui.
#pragma once
#include <filesystem>
#include <string>

namespace dtf::viewer {

enum class PathKind {
  Missing,      // nothing there (neither a file nor a frame prefix)
  Frame,        // a NOCS-layout frame with annotations (its prefix, or one of its files)
  Capture,      // a bare capture: PREFIX_color + PREFIX_depth, no mask or meta
  FrameFolder,  // a folder holding frames
  DataSet,      // a data set root (scenes/<split>/) or a folder of frame folders (the demo)
  Mesh,         // an OBJ, PLY, GLB or glTF file
  Folder,       // a folder with no frames in it or in its scenes/
  Other,        // a file that is none of these
};

struct ClassifiedPath {
  PathKind kind = PathKind::Missing;
  std::string open;  // what opens it: a frame's prefix for a frame's file, else the path itself
};

// Reads only names and the folders' listings (never an image), so the browser can classify a
// folder's entries every time it lists them.
ClassifiedPath classifyPath(const std::filesystem::path& path);
// "frame", "capture", "frame folder", "data set", "mesh", "folder", "file", "missing".
const char* pathKindName(PathKind kind);

}  // namespace dtf::viewer
