// The user-mesh part of the Latent code panel: a path to open a mesh of one's own, then its
// category and up axis (each change fits again), how it is drawn, and the fit's progress and
// Chamfer distance.
#pragma once
#include <string>

#include "app/viewer/viewer_state.h"

namespace dtf::viewer {

struct UserMeshPanel {
  // Inside an open ImGui window (the editor panel).
  void draw(ViewerState& state);
  std::string path;
};

}  // namespace dtf::viewer
