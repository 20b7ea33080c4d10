// Keyboard shortcuts: one table (listed by the help panel) and the actions they run.
#pragma once
#include <vector>

#include "app/viewer/viewer_state.h"

namespace dtf::viewer {

struct Shortcut {
  int key;  // GLFW key code; for letters the upper-case ASCII code
  const char* keys;
  const char* action;
};

const std::vector<Shortcut>& shortcuts();

void resetView(ViewerState& state);
void snapToSensor(ViewerState& state);

// Runs the action of every shortcut pressed this frame (unless ImGui is typing text). Returns true
// when the user asked to quit.
bool handleShortcuts(ViewerState& state, bool* helpOpen);

}  // namespace dtf::viewer
