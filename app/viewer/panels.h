// The viewer's panels: each a small struct whose draw(state, open) builds one ImGui window and
// edits the shared state; `open` is the window's close button (the View menu reopens it).
#pragma once
#include <string>

#include "app/viewer/viewer_state.h"

namespace dtf::viewer {

class SceneView;

// Layers and camera: toggles for grid, axes, sensor frustum, points, boxes, meshes; reset and
// snap-to-sensor.
struct ScenePanel {
  void draw(ViewerState& state, bool* open);
};

// The frame being shown: open a path, step through the folder, recent files, intrinsics, timing.
struct FramePanel {
  void draw(ViewerState& state, bool* open);
  std::string pathInput;  // the text field's content
};

// The frame's picture: colour (masks, projected ground-truth boxes) or depth with its legend.
struct ImagePanel {
  void draw(ViewerState& state, SceneView& scene, bool* open);
};

// The frame's objects: Detect (with refinement iterations), the detections with their errors
// against the ground truth, the ground truth itself; a click selects, Edit opens the code editor.
struct ObjectsPanel {
  void draw(ViewerState& state, bool* open);
  bool busy = false;     // a detection is running (set by the app each frame)
  std::string progress;  // what it is doing
};

// Mouse and keyboard controls.
struct HelpPanel {
  void draw(ViewerState& state, bool* open);
};

// The modal popup that shows state.error until dismissed.
void drawErrorPopup(ViewerState& state);

}  // namespace dtf::viewer
