// Picking objects with the mouse: a click in the 3D view or on the image panel selects the object
// under the pointer (ground truth or detection) in the Objects table and, when the code editor
// is on a detection, in the editor; a click on nothing deselects; hovering shows the object's
// category, score and size; a double click also turns the orbit camera to it.
// In the 3D view the id target (scene_view.cpp draws ground truth k as id k, detection k as
// 1000 + k) names the object whose mesh or box edge is at the pixel; where it holds none (inside
// a box without a mesh, or under the point cloud, which is drawn without an id) the pixel's ray
// is cast through the shown boxes. On the image the frame's mask names the ground truth, and the
// detections, which keep no mask, are found by their boxes along the sensor's ray.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <string>

#include "app/viewer/viewer_state.h"
#include "render/offscreen_renderer.h"
#include "render/orbit_camera.h"

namespace dtf::viewer {

struct PickHit {
  enum class Kind { None, GroundTruth, Prediction };
  Kind kind = Kind::None;
  int index = -1;  // into scene->groundTruth or state.predictions
  bool operator==(const PickHit& o) const { return kind == o.kind && index == o.index; }
  explicit operator bool() const { return kind != Kind::None; }
};

// The distance along the ray (origin, unit direction) at which it enters the pose's box (0 when
// it starts inside); none when it misses or the box is behind.
std::optional<double> rayEntersBox(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const ObjectPose& box);
// The shown object (showGroundTruth; showPredictions and predictionShown) whose box the ray enters
// first; a detection matched to that ground truth stands for it (the detections are the meshes
// on screen), so a click on a detected object picks the detection.
PickHit pickAlongRay(const ViewerState& state, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);
// The object scene_view.cpp drew with render id `id`, when it is shown; none otherwise.
PickHit hitFromRenderId(const ViewerState& state, int id);
// Pixel (u, v) (OpenCV convention: pixel centres at integers) of a width x height picture of
// state.camera's 3D view, whose id target holds idAtPixel there (-1: none).
PickHit pickInView(const ViewerState& state, double u, double v, int width, int height, int idAtPixel);
// Pixel (u, v) of the frame's image.
PickHit pickInImage(const ViewerState& state, double u, double v);

// Selects what was hit (a ground-truth object or a detection, the other selection cleared), or
// nothing; a detection picked while the editor is on another one moves the editor to it.
void applyPick(ViewerState& state, PickHit hit);
const ObjectPose* pickedPose(const ViewerState& state, PickHit hit);
// "object 2: mug, score 0.93, 0.12 x 0.09 x 0.10 m" (the tooltip).
std::string describePick(const ViewerState& state, PickHit hit);
// The orbit camera turned to the box: its centre as the target, at the distance where the box's
// diagonal spans half the view's height; yaw and pitch kept.
render::OrbitCamera focusedCamera(const render::OrbitCamera& camera, const ObjectPose& box, float verticalFovDegrees);

// Once per frame in the scene view, before drawing (the renderer's id target still holds the
// picture the user sees): the click of state.pointer, the hover tooltip.
void pickInSceneView(ViewerState& state, render::OffscreenRenderer& renderer);
// After the image panel's ImGui::Image of the width x height frame picture: its click and hover.
void pickInImagePanel(ViewerState& state, int imageWidth, int imageHeight);

}  // namespace dtf::viewer
