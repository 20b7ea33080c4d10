// The panels of the field features: the latent-code editor, the interpolation between two codes,
// and export (meshes, glTF with points and boxes, screenshots). Like panels.h, each draw() builds
// one ImGui window and edits the shared state.
#pragma once
#include <string>
#include <vector>

#include "app/viewer/user_mesh_panel.h"
#include "app/viewer/viewer_state.h"

namespace dtf::viewer {

// PCA sliders and raw values of the edited code v, template switch, reset; mesh timings.
struct EditorPanel {
  void draw(ViewerState& state, bool* open);
  bool showRaw = false;
  UserMeshPanel userMesh;  // open a mesh of one's own, its fit
};

// Endpoints A and B, t with play, and the deformation display (correspondence colours, offset
// glyphs, SDF slice).
struct InterpolationPanel {
  void draw(ViewerState& state, bool* open);
  int choiceA = -1, choiceB = -1;  // indices into endpointChoices
};

// Export of the selected / all objects or the shape on screen, and the screenshot button.
struct ExportPanel {
  void draw(ViewerState& state, bool* open);
  std::string path = "dtf-export.glb", screenshot = "dtf-screenshot.png";
  int scope = 1;  // 1: all objects, 0: the selected one
  bool cameraFrame = true, points = false, boxes = true;
  std::string message;
};

}  // namespace dtf::viewer
