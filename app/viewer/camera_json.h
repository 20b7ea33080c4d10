// A 3D view's camera as JSON text: what ctrl-C copies, ctrl-V and `--camera FILE|JSON` restore, and
// the settings file keeps under a name. One object, the orbit camera (render/orbit_camera.h) in
// degrees:
//   {"view":"scene","target":[x,y,z],"distance":d,"yaw_deg":y,"pitch_deg":p,"fov_deg":f}
// "view" is "scene" or "shape" (each has its own camera); "fov_deg" is the viewer's fixed vertical
// field of view, written so the text is complete, and checked when read (it cannot change).
#pragma once
#include <string>

#include "app/viewer/viewer_state.h"
#include "render/orbit_camera.h"

namespace dtf::viewer {

struct CameraView {
  ViewMode view = ViewMode::Scene;
  render::OrbitCamera camera;
};

// One line of JSON (numbers with 6 significant digits, enough to restore the view to a pixel).
std::string cameraToJson(const CameraView& view);
// The active view's camera (the shape view's when it is shown).
CameraView activeCamera(const ViewerState& state);

// Parses the JSON above. A missing "view" is the scene's. Throws InputError(where, ...) naming the
// key and what is wrong: not JSON, not an object, an unknown key, a missing or non-finite number,
// a distance <= 0, a pitch beyond +-88.8 degrees (the orbit's limit), another field of view.
CameraView parseCameraJson(const std::string& text, const std::string& where);
// `--camera`'s argument: inline JSON when it starts with '{', else a file holding it (InputError
// naming the file when it cannot be read).
CameraView readCameraArgument(const std::string& argument);

// Sets the camera of the view named in `view` and shows that view.
void applyCamera(ViewerState& state, const CameraView& view);

}  // namespace dtf::viewer
