#include "app/viewer/open_path.h"

#include "app/viewer/frame_actions.h"
#include "app/viewer/path_kinds.h"
#include "app/viewer/user_mesh.h"

namespace dtf::viewer {

OpenOutcome openPath(ViewerState& state, const std::string& path) {
  if (path.empty()) {
    state.error = "(no path): nothing to open";
    return OpenOutcome::Failed;
  }
  const ClassifiedPath c = classifyPath(path);
  switch (c.kind) {
    case PathKind::Frame:
    case PathKind::Capture:
    case PathKind::FrameFolder:
    case PathKind::DataSet:
      return openInput(state, c.open) ? OpenOutcome::Opened : OpenOutcome::Failed;
    case PathKind::Mesh:
      return openUserMesh(state, path) ? OpenOutcome::Opened : OpenOutcome::Failed;
    case PathKind::Folder:
      return OpenOutcome::Browse;
    case PathKind::Other:
      state.error = path + ": neither a frame (PREFIX_color.png, PREFIX_depth.png), a folder nor a mesh (OBJ, PLY, GLB, glTF)";
      return OpenOutcome::Failed;
    case PathKind::Missing:
      break;
  }
  state.error = path + ": no such file or folder";
  return OpenOutcome::Failed;
}

OpenOutcome openDroppedPaths(ViewerState& state, const std::vector<std::string>& paths, std::string* browseFolder) {
  const std::string shownBefore = state.error;  // a popup already up stays
  std::string firstError;
  for (size_t i = 0; i < paths.size(); ++i) {
    state.error = shownBefore;
    const OpenOutcome outcome = openPath(state, paths[i]);
    if (outcome == OpenOutcome::Failed) {
      if (firstError.empty()) firstError = state.error;
      continue;
    }
    if (outcome == OpenOutcome::Browse && browseFolder) *browseFolder = paths[i];
    if (paths.size() > 1) {
      std::string rest;
      for (size_t j = 0; j < paths.size(); ++j)
        if (j != i) rest += (rest.empty() ? "" : ", ") + paths[j];
      state.status += "\n" + std::to_string(paths.size()) + " paths dropped; opened " + paths[i] + ", not " + rest;
    }
    return outcome;
  }
  // None opened: the first one's reason (each names its path).
  state.error = firstError.empty() ? shownBefore : firstError;
  return OpenOutcome::Failed;
}

}  // namespace dtf::viewer
