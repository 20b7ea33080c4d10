#include "app/viewer/camera_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/viewer/scene_view.h"
#include "core/common/error.h"
#include "core/common/text_file.h"

namespace dtf::viewer {
namespace {

constexpr float kDegreesPerRadian = 180.f / 3.14159265358979f;
// render/orbit_camera.cpp clamps the pitch at 1.55 rad: a larger one would not restore as written.
constexpr float kMaxPitchDegrees = 1.55f * kDegreesPerRadian;

std::string number(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", static_cast<double>(value));
  return text;
}

float finiteNumber(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) throw InputError(where, std::string("camera JSON: missing \"") + key + "\"");
  const nlohmann::json& v = j.at(key);
  if (!v.is_number()) throw InputError(where, std::string("camera JSON: \"") + key + "\" must be a number, not " + v.dump());
  const double d = v.get<double>();
  if (!std::isfinite(d) || std::abs(d) > 1e6)
    throw InputError(where, std::string("camera JSON: \"") + key + "\" must be a finite number within +-1e6, not " + v.dump());
  return static_cast<float>(d);
}

}  // namespace

std::string cameraToJson(const CameraView& v) {
  const render::OrbitCamera& c = v.camera;
  return std::string("{\"view\":\"") + (v.view == ViewMode::Shape ? "shape" : "scene") + "\",\"target\":[" +
         number(c.target.x()) + "," + number(c.target.y()) + "," + number(c.target.z()) + "],\"distance\":" +
         number(c.distance) + ",\"yaw_deg\":" + number(c.yawRadians * kDegreesPerRadian) +
         ",\"pitch_deg\":" + number(c.pitchRadians * kDegreesPerRadian) +
         ",\"fov_deg\":" + number(SceneView::kVerticalFovDegrees) + "}";
}

CameraView activeCamera(const ViewerState& state) {
  CameraView v;
  v.view = state.viewMode;
  v.camera = state.viewMode == ViewMode::Shape ? state.shapeCamera : state.camera;
  return v;
}

CameraView parseCameraJson(const std::string& text, const std::string& where) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(where, std::string("camera JSON: not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError(where, "camera JSON: expected an object such as " + cameraToJson({}));
  for (auto it = j.begin(); it != j.end(); ++it) {
    static const char* const known[] = {"view", "target", "distance", "yaw_deg", "pitch_deg", "fov_deg"};
    const std::string& key = it.key();
    if (std::none_of(std::begin(known), std::end(known), [&](const char* k) { return key == k; }))
      throw InputError(where, "camera JSON: unknown key \"" + key +
                                  "\" (known: view, target, distance, yaw_deg, pitch_deg, fov_deg)");
  }
  CameraView v;
  if (j.contains("view")) {
    const nlohmann::json& view = j.at("view");
    if (view == "scene") v.view = ViewMode::Scene;
    else if (view == "shape") v.view = ViewMode::Shape;
    else throw InputError(where, "camera JSON: \"view\" must be \"scene\" or \"shape\", not " + view.dump());
  }
  if (!j.contains("target")) throw InputError(where, "camera JSON: missing \"target\"");
  const nlohmann::json& target = j.at("target");
  if (!target.is_array() || target.size() != 3)
    throw InputError(where, "camera JSON: \"target\" must be [x, y, z] in metres, not " + target.dump());
  const nlohmann::json xyz = {{"x", target[0]}, {"y", target[1]}, {"z", target[2]}};
  v.camera.target = {finiteNumber(xyz, "x", where), finiteNumber(xyz, "y", where), finiteNumber(xyz, "z", where)};
  v.camera.distance = finiteNumber(j, "distance", where);
  if (v.camera.distance < 1e-3f)
    throw InputError(where, "camera JSON: \"distance\" must be at least 0.001 (metres), not " + j.at("distance").dump());
  v.camera.yawRadians = finiteNumber(j, "yaw_deg", where) / kDegreesPerRadian;
  const float pitch = finiteNumber(j, "pitch_deg", where);
  if (std::abs(pitch) > kMaxPitchDegrees + 1e-3f)
    throw InputError(where, "camera JSON: \"pitch_deg\" must be within +-" + number(kMaxPitchDegrees) + ", not " +
                                j.at("pitch_deg").dump());
  v.camera.pitchRadians = std::clamp(pitch / kDegreesPerRadian, -1.55f, 1.55f);
  if (j.contains("fov_deg") && std::abs(finiteNumber(j, "fov_deg", where) - SceneView::kVerticalFovDegrees) > 1e-3f)
    throw InputError(where, "camera JSON: \"fov_deg\" " + j.at("fov_deg").dump() + ": the viewer draws at a fixed " +
                                number(SceneView::kVerticalFovDegrees) + " degree vertical field of view");
  return v;
}

CameraView readCameraArgument(const std::string& argument) {
  const size_t first = argument.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && argument[first] == '{') return parseCameraJson(argument, "--camera");
  return parseCameraJson(readWholeFile(argument), argument);
}

void applyCamera(ViewerState& state, const CameraView& v) {
  (v.view == ViewMode::Shape ? state.shapeCamera : state.camera) = v.camera;
  state.viewMode = v.view;
}

}  // namespace dtf::viewer
