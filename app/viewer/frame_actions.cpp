#include "app/viewer/frame_actions.h"

#include <algorithm>
#include <exception>

#include "app/viewer/shape_actions.h"
#include "core/common/error.h"
#include "core/io/frame_warnings.h"

namespace dtf::viewer {
namespace {

// Loads prefixes[index] of `list` into the state, or sets state.error and changes nothing.
bool show(ViewerState& state, const FrameList& list, int index) {
  try {
    auto scene = std::make_shared<FrameScene>(loadFrameScene(list.prefixes.at(index), list.read));
    const bool first = !state.scene;
    state.frames = list;
    state.frames.index = index;
    state.framePrefix = list.prefixes[index];
    state.sensor = scene->frame.intrinsics;
    state.scene = std::move(scene);
    ++state.sceneVersion;
    state.selected = -1;
    clearPredictions(state);
    if (first) state.camera = cameraForScene(*state.scene);
    // A bare capture says so: "0 ground-truth objects" reads like annotations that found nothing.
    state.status = (state.scene->frame.gt ? std::to_string(state.scene->groundTruth.size()) + " ground-truth object(s), "
                                          : std::string("no ground truth, ")) +
                   std::to_string(state.scene->cloud.points.size()) + " points";
    for (const std::string& w : frameWarnings(state.scene->frame)) state.status += "\nwarning: " + w;
    return true;
  } catch (const std::exception& e) {
    state.error = e.what();
    return false;
  }
}

}  // namespace

bool openInput(ViewerState& state, const std::string& input) {
  FrameList list;
  try {
    list = resolveFrameInput(input, state.frameRead);
  } catch (const std::exception& e) {
    state.error = e.what();
    return false;
  }
  if (!show(state, list, list.index)) return false;
  state.settings.addRecent(input);
  if (state.persistSettings && !settingsFolder().empty()) {
    try {
      saveSettings(settingsFolder() / "settings.json", state.settings);
    } catch (const std::exception& e) {
      state.status = std::string("settings not saved: ") + e.what();
    }
  }
  return true;
}

bool openCapture(ViewerState& state, const CaptureSpec& spec) {
  FrameList list;
  try {
    list = captureFrameList(spec);
  } catch (const std::exception& e) {
    state.error = e.what();
    return false;
  }
  return show(state, list, 0);
}

bool stepFrame(ViewerState& state, int delta) {
  if (state.frames.prefixes.empty()) return false;
  const int n = static_cast<int>(state.frames.prefixes.size());
  const int index = std::clamp(state.frames.index + delta, 0, n - 1);
  if (index == state.frames.index) return false;
  return show(state, state.frames, index);
}

void selectObject(ViewerState& state, int k) {
  const int n = state.scene ? static_cast<int>(state.scene->groundTruth.size()) : 0;
  state.selected = (k >= 0 && k < n) ? k : -1;
}

render::OrbitCamera cameraForScene(const FrameScene& scene) {
  render::OrbitCamera c = ViewerState::defaultCamera();
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  float radius = 0.3f;
  if (!scene.groundTruth.empty()) {
    for (const SceneObject& o : scene.groundTruth) centre += o.pose.t.cast<float>();
    centre /= static_cast<float>(scene.groundTruth.size());
    for (const SceneObject& o : scene.groundTruth)
      radius = std::max(radius, (o.pose.t.cast<float>() - centre).norm() + 0.5f * static_cast<float>(o.pose.size.norm()));
  } else if (!scene.cloud.points.empty()) {
    for (const auto& p : scene.cloud.points) centre += p;
    centre /= static_cast<float>(scene.cloud.points.size());
  } else {
    return c;
  }
  c.target = centre;
  // The view cone (50 degrees vertical) holds a sphere of this radius with some margin.
  c.distance = std::max(0.4f, 2.6f * radius);
  c.yawRadians = 0.55f;
  c.pitchRadians = 0.5f;
  return c;
}

}  // namespace dtf::viewer
