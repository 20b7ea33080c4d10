// Everything the viewer's panels and its 3D view share: panels read and edit it, the scene view
// draws from it. One struct so that the UI logic can be tested without a picture.
#pragma once
#include <memory>
#include <string>

#include "app/viewer/code_editor.h"
#include "app/viewer/edit_history.h"
#include "app/viewer/frame_list.h"
#include "app/viewer/frame_scene.h"
#include "app/viewer/interpolation.h"
#include "app/viewer/panel_layout.h"
#include "app/viewer/pointer_gesture.h"
#include "app/viewer/ui_items.h"
#include "app/viewer/predicted_objects.h"
#include "app/viewer/screenshot.h"
#include "app/viewer/shape_camera.h"
#include "app/viewer/user_mesh.h"
#include "app/viewer/viewer_settings.h"
#include "core/geometry/camera_intrinsics.h"
#include "render/orbit_camera.h"

namespace dtf::viewer {

enum class ImageMode { Color, Depth };
// Scene: the frame in the camera frame. Shape: one field shape (the code editor's or the
// interpolation's) alone at the origin of its canonical frame.
enum class ViewMode { Scene, Shape };
enum class ShapeSource { Editor, Interpolation };

struct ViewerState {
  render::OrbitCamera camera = defaultCamera();
  CameraIntrinsics sensor = CameraIntrinsics::camera25();  // the RGB-D camera at the world origin
  bool showGrid = true, showAxes = true, showSensor = true;
  // 3D layers of the opened frame.
  bool showPoints = true, showBoxes = true, showMeshes = true;
  float pointSizePx = 2.f;
  // Image panel layers.
  ImageMode imageMode = ImageMode::Color;
  bool imageMasks = true, imageBoxes = true;

  std::string framePrefix;  // the frame shown ("" when none)
  FrameList frames;
  // How a frame the user opens is read: annotations when there, --intrinsics and --depth-scale.
  FrameReadOptions frameRead = viewerReadOptions();
  std::shared_ptr<const FrameScene> scene;  // null until a frame opened
  long sceneVersion = 0;                    // bumped whenever `scene` changes (GPU copies follow)
  int selected = -1;                        // index into scene->groundTruth, -1 for none

  // Detect (the pipeline's objects on the open frame, red boxes).
  std::vector<PredictedObject> predictions;
  long predictionsVersion = 0;  // bumped whenever `predictions` (or their meshes) change
  int selectedPrediction = -1;
  std::vector<std::string> leftOutDetections;  // DetectionOutcome::leftOut of the last run
  // Detections scoring below this are left out of the table, the boxes and the meshes (the
  // Objects panel says how many, and its slider lowers it); the selected one always shows.
  float minListedScore = 0.05f;
  bool showPredictions = true, showGroundTruth = true;
  int refineIterations = 0;
  bool detectRequested = false;  // the Detect button; the app starts the worker
  std::string detectStatus;      // last run: objects found, time; or what is missing

  // The deformable template field without libtorch (assets/field/field.dtfw); null when absent.
  std::shared_ptr<const field::FieldWeights> field;
  std::string fieldStatus;
  CodeEditor editor;
  Interpolation interpolation;
  ViewMode viewMode = ViewMode::Scene;
  ShapeSource shapeSource = ShapeSource::Editor;
  render::OrbitCamera shapeCamera = shapeCameraFor(Category::Mug);  // aimShapeCamera: the shape's category
  bool interacting = false;  // a slider is being dragged: shapes re-mesh coarse

  // A mesh of the user's own in the shape view (user_mesh.h): the file, its normalised mesh, the
  // fit of the field's code to it (run by the app's UserMeshFitJob when fitRequested).
  UserMesh userMesh;

  // The 3D view's mouse this frame (pointer_gesture.h): orbit/pan motion since the press, and a
  // click (not a drag) or double click with where it was, for picking.
  PointerGesture pointer;
  UiItems uiItems;  // widgets drawn this frame (ui_items.h), cleared at its start: for --state-out

  // Undo / redo of the shape edits (edit_history.h: the app observes the state once per frame)
  // and whether its panel (history_panel.h) is open.
  EditHistory history;
  bool historyOpen = false;

  // The file browser (file_browser.h: File > Open..., ctrl-O, --panel browser, --browse DIR,
  // a dropped folder without frames): whether it is open, and the folder it shows.
  bool browserOpen = false;
  std::string browserFolder;

  std::string screenshotRequest;  // written after the next frame, then cleared
  // Screenshots: whole window or 3D view, transparent, supersampled (screenshot.h; the
  // Screenshot menu and --screenshot-scope / --transparent / --supersample set them).
  ScreenshotSettings screenshot;

  std::string error;   // shown in a modal popup until dismissed; the previous scene stays
  std::string status;  // one line shown in the frame panel
  ViewerSettings settings;
  bool persistSettings = false;  // window mode: recent files are saved

  PanelLayout layout;  // where the panels go (recomputed from the window size every frame)

  long frameNumber = 0;     // frames drawn (the render loop's count, not the data set's frame)
  float frameSeconds = 0.f;  // the last frame's time step
  bool timedFrames = false;  // a window: frameSeconds is measured; headless: a fixed step
  // Orbit view of the space in front of the sensor: 1 m ahead, seen from above-left.
  static render::OrbitCamera defaultCamera() {
    render::OrbitCamera c;
    c.target = {0.f, 0.f, 1.f};
    c.distance = 2.4f;
    c.yawRadians = 0.7f;
    c.pitchRadians = 0.45f;
    return c;
  }
};

}  // namespace dtf::viewer
