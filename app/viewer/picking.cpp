#include "app/viewer/picking.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "app/viewer/frame_actions.h"
#include "app/viewer/scene_view.h"
#include "app/viewer/shape_actions.h"
#include "render/pinhole_projection.h"

namespace dtf::viewer {
namespace {

// scene_view.cpp's ids: ground truth k, detection kPredictionId + k.
constexpr int kPredictionId = 1000;

bool groundTruthShown(const ViewerState& state, int k) {
  return state.showGroundTruth && state.scene && k >= 0 && k < static_cast<int>(state.scene->groundTruth.size());
}
bool detectionShown(const ViewerState& state, int k) {
  return state.showPredictions && k >= 0 && predictionShown(state, static_cast<size_t>(k));
}

struct RayHit {
  int index = -1;
  double distance = std::numeric_limits<double>::infinity();
};

// The nearest shown ground truth and every shown detection the ray enters; a detection matched
// to that ground truth wins over it, else the nearer of the two.
PickHit nearestAlongRay(const ViewerState& state, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  RayHit truth, detection;
  int matched = -1;
  if (state.scene) {
    for (int k = 0; k < static_cast<int>(state.scene->groundTruth.size()); ++k)
      if (groundTruthShown(state, k))
        if (auto d = rayEntersBox(origin, direction, state.scene->groundTruth[static_cast<size_t>(k)].pose); d && *d < truth.distance)
          truth = {k, *d};
  }
  for (int k = 0; k < static_cast<int>(state.predictions.size()); ++k) {
    if (!detectionShown(state, k)) continue;
    const PredictedObject& p = state.predictions[static_cast<size_t>(k)];
    auto d = rayEntersBox(origin, direction, p.pose);
    if (!d) continue;
    if (truth.index >= 0 && p.groundTruth == truth.index && matched < 0) matched = k;
    if (*d < detection.distance) detection = {k, *d};
  }
  if (matched >= 0) return {PickHit::Kind::Prediction, matched};
  if (truth.index >= 0 && truth.distance <= detection.distance) return {PickHit::Kind::GroundTruth, truth.index};
  if (detection.index >= 0) return {PickHit::Kind::Prediction, detection.index};
  return {};
}

}  // namespace

std::optional<double> rayEntersBox(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const ObjectPose& box) {
  // Slabs in the box's own frame.
  const Eigen::Vector3d o = box.R.transpose() * (origin - box.t), d = box.R.transpose() * direction;
  double enter = 0, leave = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double half = 0.5 * box.size[a];
    if (std::abs(d[a]) < 1e-12) {
      if (std::abs(o[a]) > half) return std::nullopt;
      continue;
    }
    double t0 = (-half - o[a]) / d[a], t1 = (half - o[a]) / d[a];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
    if (enter > leave) return std::nullopt;
  }
  return enter;
}

PickHit pickAlongRay(const ViewerState& state, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  return nearestAlongRay(state, origin, direction.normalized());
}

PickHit hitFromRenderId(const ViewerState& state, int id) {
  if (id >= kPredictionId) return detectionShown(state, id - kPredictionId) ? PickHit{PickHit::Kind::Prediction, id - kPredictionId} : PickHit{};
  return groundTruthShown(state, id) ? PickHit{PickHit::Kind::GroundTruth, id} : PickHit{};
}

PickHit pickInView(const ViewerState& state, double u, double v, int width, int height, int idAtPixel) {
  if (const PickHit byId = hitFromRenderId(state, idAtPixel)) {
    // A ground truth's edge or mesh under its matched detection's box still means the detection.
    if (byId.kind == PickHit::Kind::GroundTruth)
      for (int k = 0; k < static_cast<int>(state.predictions.size()); ++k)
        if (detectionShown(state, k) && state.predictions[static_cast<size_t>(k)].groundTruth == byId.index)
          return {PickHit::Kind::Prediction, k};
    return byId;
  }
  const CameraIntrinsics view = render::intrinsicsForFov(width, height, SceneView::kVerticalFovDegrees);
  const Eigen::Matrix4d worldToCamera = state.camera.worldToCamera().cast<double>();
  const Eigen::Matrix3d toWorld = worldToCamera.topLeftCorner<3, 3>().transpose();
  const Eigen::Vector3d direction = toWorld * view.backProject(u, v, 1.0);
  return pickAlongRay(state, state.camera.position().cast<double>(), direction);
}

PickHit pickInImage(const ViewerState& state, double u, double v) {
  if (!state.scene) return {};
  const RgbdFrame& frame = state.scene->frame;
  std::optional<int> masked;
  const int x = static_cast<int>(std::lround(u)), y = static_cast<int>(std::lround(v));
  if (state.showGroundTruth && !frame.mask.empty() && x >= 0 && y >= 0 && x < frame.mask.cols && y < frame.mask.rows) {
    const int id = frame.mask.at<unsigned char>(y, x);
    const auto& objects = state.scene->groundTruth;
    for (int k = 0; k < static_cast<int>(objects.size()); ++k)
      if (id != 255 && objects[static_cast<size_t>(k)].instanceId == id) masked = k;
  }
  const Eigen::Vector3d direction = frame.intrinsics.backProject(u, v, 1.0).normalized();
  // The mask is the visible surface: its object, or the detection matched to it, which stands for it.
  if (masked) {
    for (int k = 0; k < static_cast<int>(state.predictions.size()); ++k)
      if (detectionShown(state, k) && state.predictions[static_cast<size_t>(k)].groundTruth == *masked) return {PickHit::Kind::Prediction, k};
    return {PickHit::Kind::GroundTruth, *masked};
  }
  // Off every mask: only a detection's box can be there (the ground truth is its mask).
  RayHit detection;
  for (int k = 0; k < static_cast<int>(state.predictions.size()); ++k)
    if (detectionShown(state, k))
      if (auto d = rayEntersBox(Eigen::Vector3d::Zero(), direction, state.predictions[static_cast<size_t>(k)].pose); d && *d < detection.distance)
        detection = {k, *d};
  return detection.index >= 0 ? PickHit{PickHit::Kind::Prediction, detection.index} : PickHit{};
}

void applyPick(ViewerState& state, PickHit hit) {
  if (hit.kind == PickHit::Kind::Prediction) {
    selectObject(state, -1);
    selectPrediction(state, hit.index);
    if (state.editor.active() && state.editor.prediction() >= 0 && state.editor.prediction() != hit.index) editPrediction(state, hit.index);
  } else {
    selectPrediction(state, -1);
    selectObject(state, hit.kind == PickHit::Kind::GroundTruth ? hit.index : -1);
  }
}

const ObjectPose* pickedPose(const ViewerState& state, PickHit hit) {
  if (hit.kind == PickHit::Kind::Prediction && hit.index < static_cast<int>(state.predictions.size()))
    return &state.predictions[static_cast<size_t>(hit.index)].pose;
  if (hit.kind == PickHit::Kind::GroundTruth && state.scene && hit.index < static_cast<int>(state.scene->groundTruth.size()))
    return &state.scene->groundTruth[static_cast<size_t>(hit.index)].pose;
  return nullptr;
}

std::string describePick(const ViewerState& state, PickHit hit) {
  const ObjectPose* pose = pickedPose(state, hit);
  if (!pose) return "";
  char size[64];
  std::snprintf(size, sizeof size, "%.2f x %.2f x %.2f m", pose->size.x(), pose->size.y(), pose->size.z());
  if (hit.kind == PickHit::Kind::GroundTruth)
    return "ground truth " + std::to_string(hit.index) + ": " +
           categoryName(state.scene->groundTruth[static_cast<size_t>(hit.index)].category) + ", " + size;
  const PredictedObject& p = state.predictions[static_cast<size_t>(hit.index)];
  char score[32];
  std::snprintf(score, sizeof score, ", score %.2f, ", p.score);
  return "object " + std::to_string(hit.index) + ": " + categoryName(p.category) + score + size;
}

render::OrbitCamera focusedCamera(const render::OrbitCamera& camera, const ObjectPose& box, float verticalFovDegrees) {
  render::OrbitCamera c = camera;
  c.target = box.t.cast<float>();
  const double halfFov = 0.5 * verticalFovDegrees * 3.14159265358979 / 180.0;
  c.distance = static_cast<float>(std::max(0.05, box.size.norm() / std::tan(halfFov)));
  return c;
}

void pickInSceneView(ViewerState& state, render::OffscreenRenderer& renderer) {
  if (state.viewMode != ViewMode::Scene || !state.scene) return;
  const ImGuiIO& io = ImGui::GetIO();
  if (io.DisplaySize.x <= 0 || io.DisplaySize.y <= 0) return;
  // ImGui's positions are window points; the renderer's pixels may be more (high DPI).
  const float sx = static_cast<float>(renderer.width()) / io.DisplaySize.x, sy = static_cast<float>(renderer.height()) / io.DisplaySize.y;
  auto pickAt = [&](float x, float y) {
    const int px = static_cast<int>(std::floor(x * sx)), py = static_cast<int>(std::floor(y * sy));
    if (px < 0 || py < 0 || px >= renderer.width() || py >= renderer.height()) return PickHit{};
    return pickInView(state, px, py, renderer.width(), renderer.height(), renderer.readIdAt(px, py));
  };
  const PointerGesture& pointer = state.pointer;
  if (pointer.clicked) {
    const PickHit hit = pickAt(pointer.clickX, pointer.clickY);
    applyPick(state, hit);
    if (pointer.doubleClicked)
      if (const ObjectPose* pose = pickedPose(state, hit)) state.camera = focusedCamera(state.camera, *pose, SceneView::kVerticalFovDegrees);
    return;
  }
  const bool buttonDown = io.MouseDown[0] || io.MouseDown[1] || io.MouseDown[2];
  if (io.WantCaptureMouse || buttonDown || !ImGui::IsMousePosValid()) return;
  if (const PickHit hit = pickAt(io.MousePos.x, io.MousePos.y)) ImGui::SetTooltip("%s", describePick(state, hit).c_str());
}

void pickInImagePanel(ViewerState& state, int imageWidth, int imageHeight) {
  if (!state.scene || !ImGui::IsItemHovered()) return;
  const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax(), mouse = ImGui::GetIO().MousePos;
  if (max.x <= min.x || max.y <= min.y) return;
  // The panel shows the frame's picture scaled: back to its pixels (centres at integers).
  const double u = (mouse.x - min.x) / (max.x - min.x) * imageWidth - 0.5, v = (mouse.y - min.y) / (max.y - min.y) * imageHeight - 0.5;
  const PickHit hit = pickInImage(state, u, v);
  if (ImGui::IsMouseClicked(0)) {
    applyPick(state, hit);
    if (ImGui::IsMouseDoubleClicked(0))
      if (const ObjectPose* pose = pickedPose(state, hit)) state.camera = focusedCamera(state.camera, *pose, SceneView::kVerticalFovDegrees);
  } else if (hit) {
    ImGui::SetTooltip("%s", describePick(state, hit).c_str());
  }
}

}  // namespace dtf::viewer
