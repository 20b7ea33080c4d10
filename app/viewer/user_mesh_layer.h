// The user's mesh (user_mesh.h) on the GPU, drawn in the shape view with the field's
// reconstruction of its fit: its edges in grey over the reconstruction, or solid grey in its
// place. Copies follow UserMesh::version.
#pragma once
#include <Eigen/Core>

#include "app/viewer/viewer_state.h"
#include "render/offscreen_renderer.h"

namespace dtf::viewer {

class UserMeshLayer {
 public:
  // Whether the shape view shows the user mesh at all: one is open, the editor holds its fit
  // (or the template while it is being fitted), and it is not hidden.
  static bool shown(const ViewerState& state);
  // Solid: the mesh is drawn instead of the reconstruction.
  static bool replacesShape(const ViewerState& state);
  void draw(render::OffscreenRenderer& renderer, const ViewerState& state, const Eigen::Matrix4f& canonicalToCamera);

 private:
  void sync(const UserMesh& mesh);
  long version_ = -1;
  render::GpuMesh solid_;
  render::GpuLines edges_;
};

// Each edge of the triangles once, as GpuLines endpoint pairs.
std::vector<Eigen::Vector3f> uniqueEdgeEndpoints(const TriangleMesh& mesh);

}  // namespace dtf::viewer
