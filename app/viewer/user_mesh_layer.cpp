#include "app/viewer/user_mesh_layer.h"

#include <algorithm>
#include <cstdint>

namespace dtf::viewer {

std::vector<Eigen::Vector3f> uniqueEdgeEndpoints(const TriangleMesh& mesh) {
  std::vector<uint64_t> keys;
  keys.reserve(mesh.triangles.size() * 3);
  for (const Eigen::Vector3i& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = static_cast<uint32_t>(t[k]), b = static_cast<uint32_t>(t[(k + 1) % 3]);
      keys.push_back((static_cast<uint64_t>(std::min(a, b)) << 32) | std::max(a, b));
    }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<Eigen::Vector3f> ends;
  ends.reserve(2 * keys.size());
  for (uint64_t key : keys) {
    ends.push_back(mesh.vertices[static_cast<size_t>(key >> 32)]);
    ends.push_back(mesh.vertices[static_cast<size_t>(key & 0xffffffffu)]);
  }
  return ends;
}

bool UserMeshLayer::shown(const ViewerState& state) {
  return state.viewMode == ViewMode::Shape && state.shapeSource == ShapeSource::Editor &&
         state.userMesh.display != UserMeshDisplay::Hidden && editorOnUserMesh(state) && !state.userMesh.mesh.empty();
}

bool UserMeshLayer::replacesShape(const ViewerState& state) {
  return shown(state) && state.userMesh.display == UserMeshDisplay::Solid;
}

void UserMeshLayer::sync(const UserMesh& mesh) {
  if (version_ == mesh.version) return;
  version_ = mesh.version;
  solid_.update(mesh.mesh);
  edges_.update(uniqueEdgeEndpoints(mesh.outline.empty() ? mesh.mesh : mesh.outline));
}

void UserMeshLayer::draw(render::OffscreenRenderer& renderer, const ViewerState& state, const Eigen::Matrix4f& canonicalToCamera) {
  if (!shown(state)) return;
  sync(state.userMesh);
  if (state.userMesh.display == UserMeshDisplay::Solid) {
    render::MeshStyle style;
    style.color = Eigen::Vector3f(0.62f, 0.63f, 0.66f);
    renderer.drawMesh(solid_, canonicalToCamera, -1, style);
  } else {
    renderer.drawLines(edges_, canonicalToCamera, 1.f, -1, Eigen::Vector3f(0.35f, 0.36f, 0.40f));
  }
}

}  // namespace dtf::viewer
