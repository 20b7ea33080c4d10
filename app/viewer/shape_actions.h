// State changes of the shape features: taking a Detect outcome, selecting and editing a detected
// object's code, starting an interpolation. Each leaves state consistent (selection in range,
// editor on an existing object) so the panels and the scene view never see a half-done change.
#pragma once
#include <optional>
#include <string>

#include "app/viewer/detection_job.h"
#include "app/viewer/viewer_state.h"

namespace dtf::viewer {

// Replaces the predictions, highest score first (so object K, the table's row K and --select K
// agree); a stale outcome, for another scene, is dropped (returns false); an error goes to
// state.error.
bool applyDetections(ViewerState& state, DetectionOutcome outcome);
// Whether detection k is listed and drawn: its score reaches state.minListedScore, or it is
// the selected one.
bool predictionShown(const ViewerState& state, size_t k);
// How many detections the score filter leaves out.
int hiddenPredictions(const ViewerState& state);
void clearPredictions(ViewerState& state);  // a new frame opened
void selectPrediction(ViewerState& state, int k);

// Opens the code editor on detection k's code (the view switches to the shape), or on a free
// shape of `category`'s template when k < 0.
bool editPrediction(ViewerState& state, int k);
bool editTemplate(ViewerState& state, Category category);
// The shape view's camera to the start view of the shown shape's category (shape_camera.h).
void aimShapeCamera(ViewerState& state);
// The category of the shape the shape view shows (editor or interpolation); none: nothing shown.
std::optional<Category> shownShapeCategory(const ViewerState& state);

// The editor's current code back into detection k's mesh (when it edits one): the scene shows
// the edited shape at the object's pose.
void applyEditorToPrediction(ViewerState& state);

// "A,B,T" (interpolation.h's endpoint names); errors to state.error. Switches to the shape view.
bool startInterpolation(ViewerState& state, const std::string& spec);

// Cells per axis of the detections' meshes in the scene.
constexpr int kDetectionMeshResolution = 48;

// Meshes one detection still without a mesh; re-meshes the live shapes that need it (coarse while state.interacting); advances a playing
// interpolation. Called once per frame.
void updateShapes(ViewerState& state, float deltaSeconds);

}  // namespace dtf::viewer
