#include "app/viewer/state_report.h"

#include "app/viewer/camera_json.h"
#include <imgui.h>

#include "app/viewer/scene_view.h"
#include "core/common/atomic_file.h"
#include "core/common/category.h"
#include "render/pinhole_projection.h"

namespace dtf::viewer {
namespace {

nlohmann::json cameraJson(const render::OrbitCamera& c) {
  return {{"target", {c.target.x(), c.target.y(), c.target.z()}},
          {"distance", c.distance},
          {"yaw", c.yawRadians},
          {"pitch", c.pitchRadians}};
}

// Where each object's centre shows in the scene view of a width x height window (ImGui's points),
// null when behind the camera: what a test clicks to pick it.
nlohmann::json screenCentres(const ViewerState& state, const std::vector<ObjectPose>& poses, float width, float height) {
  nlohmann::json out = nlohmann::json::array();
  const CameraIntrinsics k =
      render::intrinsicsForFov(static_cast<int>(width), static_cast<int>(height), SceneView::kVerticalFovDegrees);
  const Eigen::Matrix4f toCamera = state.camera.worldToCamera();
  for (const ObjectPose& pose : poses) {
    const Eigen::Vector4f h = toCamera * Eigen::Vector4f(pose.t.x(), pose.t.y(), pose.t.z(), 1.f);
    const Eigen::Vector3d p = h.head<3>().cast<double>();
    if (p.z() <= 0) {
      out.push_back(nullptr);
      continue;
    }
    const Eigen::Vector2d uv = k.project(p);
    out.push_back({uv.x(), uv.y()});
  }
  return out;
}

}  // namespace

nlohmann::json stateReportJson(const ViewerState& state, float viewWidth, float viewHeight) {
  nlohmann::json j;
  j["frame_prefix"] = state.framePrefix;
  j["scene_open"] = state.scene != nullptr;
  j["view"] = state.viewMode == ViewMode::Shape ? "shape" : "scene";
  j["selected"] = state.selected;
  j["selected_prediction"] = state.selectedPrediction;
  j["predictions"] = state.predictions.size();
  j["detect_status"] = state.detectStatus;
  j["editor"] = {{"active", state.editor.active()},
                 {"category", state.editor.active() ? categoryName(state.editor.category()) : std::string()},
                 {"template", state.editor.active() ? categoryName(state.editor.templateCategory()) : std::string()},
                 {"prediction", state.editor.prediction()},
                 {"code", state.editor.code()}};
  j["camera"] = cameraJson(state.camera);
  j["shape_camera"] = cameraJson(state.shapeCamera);
  j["camera_json"] = cameraToJson(activeCamera(state));  // what ctrl-C copies (camera_json.h)
  j["layers"] = {{"grid", state.showGrid}, {"axes", state.showAxes},     {"sensor", state.showSensor},
                 {"points", state.showPoints}, {"boxes", state.showBoxes}, {"meshes", state.showMeshes}};
  j["image_mode"] = state.imageMode == ImageMode::Depth ? "depth" : "color";
  j["clicks"] = state.pointer.clicks;
  j["undo_depth"] = state.history.undoDepth();  // edit_history.h
  j["redo_depth"] = state.history.redoDepth();
  j["browser"] = {{"open", state.browserOpen}, {"folder", state.browserFolder}};  // file_browser.h
  j["error"] = state.error;
  j["status"] = state.status;
  j["items"] = state.uiItems;
  if (viewWidth > 0 && viewHeight > 0 && state.viewMode == ViewMode::Scene) {
    std::vector<ObjectPose> truth, predicted;
    if (state.scene)
      for (const SceneObject& o : state.scene->groundTruth) truth.push_back(o.pose);
    for (const PredictedObject& o : state.predictions) predicted.push_back(o.pose);
    j["truth_on_screen"] = screenCentres(state, truth, viewWidth, viewHeight);
    j["predictions_on_screen"] = screenCentres(state, predicted, viewWidth, viewHeight);
    // The band between the panel columns, where the 3D view is not covered.
    j["view_band"] = {state.layout.centreLeft(), state.layout.centreRight()};
  }
  return j;
}

bool StateReporter::write(const ViewerState& state, bool detecting) {
  if (file_.empty()) return false;
  const ImGuiViewport* viewport = ImGui::GetCurrentContext() ? ImGui::GetMainViewport() : nullptr;
  nlohmann::json j = viewport ? stateReportJson(state, viewport->Size.x, viewport->Size.y) : stateReportJson(state);
  j["detecting"] = detecting;
  std::string text = j.dump();
  if (text == last_) return false;
  last_ = text;
  j["frame"] = state.frameNumber;
  writeBytesAtomically(file_, j.dump(1) + "\n");
  return true;
}

}  // namespace dtf::viewer
