// Export from the viewer: the selected object or all objects as glTF (.glb / .gltf), PLY or OBJ;
// in the canonical frame (each object's own frame, diagonal 1) or in the camera frame at the
// estimated pose, optionally with the frame's point cloud and the boxes (glTF only: PLY and OBJ
// hold one triangle mesh). In the shape view, the shape on screen. Every write is atomic.
#pragma once
#include <string>

#include "app/viewer/viewer_state.h"

namespace dtf::viewer {

struct ExportRequest {
  std::string path;          // the extension picks the format
  bool allObjects = false;   // else the selected one
  bool cameraFrame = true;   // else canonical
  bool pointCloud = false;   // glTF, camera frame only
  bool boxes = true;         // glTF only
};

// Returns a one-line summary ("wrote 3 objects to x.glb"); throws InputError naming the file, or
// saying what is missing (nothing selected, no meshes).
std::string exportObjects(const ViewerState& state, const ExportRequest& request);

}  // namespace dtf::viewer
