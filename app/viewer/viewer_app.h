// The viewer's frame loop, the same with a window and headless. Each frame, in this order:
//   1. host.beginFrame: input, framebuffer size, ImGui::NewFrame;
//   2. the user's UI first (menu bar, shortcuts, error popup): it may change the data the rest draws;
//   3. the panels, each draw(state, &open);
//   4. the scene (camera input, then the 3D layers) into the renderer;
//   5. host.endFrame: ImGui::Render drawn over the scene, shown in the window;
//   6. a requested screenshot (button, F12, and with --frames the last frame's: screenshot.h).
// Detect runs on a worker (detection_job.h) polled at step 2; shapes re-mesh at step 2 too.
#pragma once
#include <memory>

#include "app/viewer/detection_job.h"
#include "app/viewer/file_browser.h"
#include "app/viewer/panels.h"
#include "app/viewer/shape_panels.h"
#include "app/viewer/state_report.h"
#include "app/viewer/user_mesh_fit_job.h"
#include "app/viewer/viewer_options.h"
#include "app/viewer/viewer_state.h"

namespace dtf::viewer {

class ViewerHost;
class SceneView;

class ViewerApp {
 public:
  // Opens options.framePrefix, else the bundled demo (unless options.noDemo); a failure shows in
  // the error popup. Window mode (persistSettings) reads the recent files.
  explicit ViewerApp(ViewerOptions options, bool persistSettings = false);
  // Runs until the window closes, Esc, or `frames` frames; returns the exit status.
  int run();

  // One frame on `host` (public so tests can step the loop headless).
  bool frame(ViewerHost& host, SceneView& scene, float deltaSeconds);
  ViewerState& state() { return state_; }
  DetectionJob& detection() { return *detection_; }
  // Headless and tests: blocks until a running Detect has finished and applies its outcome.
  void finishDetection();

 private:
  void drawMenuBar();
  void pollDetection();
  void openDrops(ViewerHost& host);  // paths dropped onto the window (open_path.h)
  int runBench(ViewerHost& host, SceneView& scene);

  ViewerOptions options_;
  ViewerState state_;
  ScenePanel scenePanel_;
  FramePanel framePanel_;
  ImagePanel imagePanel_;
  ObjectsPanel objectsPanel_;
  HelpPanel helpPanel_;
  EditorPanel editorPanel_;
  InterpolationPanel interpolationPanel_;
  ExportPanel exportPanel_;
  FileBrowserPanel browserPanel_;  // open while state_.browserOpen
  std::unique_ptr<DetectionJob> detection_;
  std::unique_ptr<UserMeshFitJob> userMeshFit_;  // the fit of a user mesh (user_mesh.h)
  bool sceneOpen_ = true, frameOpen_ = true, imageOpen_ = true, objectsOpen_ = true, helpOpen_ = false;
  bool editorOpen_ = false, interpolationOpen_ = false, exportOpen_ = false;
  bool quit_ = false;
  StateReporter stateReport_;  // --state-out
};

}  // namespace dtf::viewer
