// Shape edits from the command line (--edit-steps, --undo): each step changes the code editor or
// the interpolation as its panel would and becomes one history entry, so a headless run can show
// what a user's slider drags and ctrl-Z leave (the History panel's picture, tests).
#pragma once
#include <string>
#include <vector>

#include "app/viewer/viewer_state.h"

namespace dtf::viewer {

// Steps: "pcK=V" (PCA slider K, counted from 1, to V std), "vI=V" (raw value v[I]),
// "template=CATEGORY", "reset" (the editor's), "t=V", "speed=V" (the interpolation's). Then
// `undo` entries are undone. The first bad step stops the script with state.error naming it.
void runEditSteps(ViewerState& state, const std::vector<std::string>& steps, int undo);

}  // namespace dtf::viewer
