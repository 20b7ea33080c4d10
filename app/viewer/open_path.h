// Opening whatever the user hands the viewer (a dropped path, a browser entry, a typed path) by
// what it is (path_kinds.h): frames, captures, folders of frames and data set roots through
// openInput (frame_actions.h), a mesh file in the shape view, any other folder in the file
// browser. Failures go to state.error naming the path, as everywhere in the viewer.
#pragma once
#include <string>
#include <vector>

#include "app/viewer/viewer_state.h"

namespace dtf::viewer {

enum class OpenOutcome {
  Opened,  // a frame or a mesh is on screen now
  Browse,  // a folder without frames: the caller shows it in the file browser
  Failed,  // state.error says why; what was on screen stays
};

OpenOutcome openPath(ViewerState& state, const std::string& path);

// Paths dropped onto the window together: the first one that opens (or is a folder to browse)
// wins, the rest are named on the status line. browseFolder receives the folder for Browse.
OpenOutcome openDroppedPaths(ViewerState& state, const std::vector<std::string>& paths, std::string* browseFolder);

}  // namespace dtf::viewer
