// The viewer's panels: each a small struct whose draw(state, open) builds one ImGui window and
// edits the shared state; `open` is the window's close button (the View menu reopens it).
#pragma once
#include "app/viewer/viewer_state.h"

namespace dtf::viewer {

// Layers and camera: toggles for grid, axes and sensor frustum; reset and snap-to-sensor.
struct ScenePanel {
  void draw(ViewerState& state, bool* open);
};

// The frame being shown (path, intrinsics) and the frame timing.
struct FramePanel {
  void draw(ViewerState& state, bool* open);
};

// Mouse and keyboard controls.
struct HelpPanel {
  void draw(ViewerState& state, bool* open);
};

}  // namespace dtf::viewer
