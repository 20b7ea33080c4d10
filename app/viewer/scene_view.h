// The viewer's GPU side: mouse orbit/pan/zoom of the state's camera and the drawing of the 3D
// layers (ground grid, axes, the sensor's frustum, the frame's point cloud, its boxes with their
// axes and its meshes at their poses, and the detections' red boxes and meshes; or, in the shape
// view, one field shape with its correspondence colours, offset glyphs and SDF slice), plus the image panel's texture. GPU copies follow
// state.sceneVersion.
#pragma once
#include <memory>
#include <vector>

#include "app/viewer/image_texture.h"
#include "app/viewer/user_mesh_layer.h"
#include "app/viewer/viewer_state.h"
#include "render/gpu_mesh.h"
#include "render/gpu_point_cloud.h"
#include "render/offscreen_renderer.h"

namespace dtf::viewer {

class SceneView {
 public:
  SceneView();  // needs the GL context current

  // Orbit (left drag), pan (right or middle drag), zoom (wheel) from ImGui's input, unless the
  // mouse is over an ImGui window; the shape view has its own camera.
  void handleInput(ViewerState& state, float focalPx) const;
  // The live shape the shape view shows (editor or interpolation), null when none.
  static const LiveShape* activeShape(const ViewerState& state);
  // Clears and draws every visible layer into `renderer` through the state's orbit camera.
  void draw(render::OffscreenRenderer& renderer, const ViewerState& state);
  // The image panel's picture (colour with masks and boxes, or colour-mapped depth), re-made when
  // the scene, the mode, a layer toggle or the selection changed. Empty without a scene.
  const ImageTexture& frameImage(const ViewerState& state);
  const ImageTexture& depthLegend();

  static constexpr float kVerticalFovDegrees = 50.f;

 private:
  void syncScene(const ViewerState& state);
  void syncPredictions(const ViewerState& state);
  void syncShape(const LiveShape& shape);
  void drawScene(render::OffscreenRenderer& renderer, const ViewerState& state, const Eigen::Matrix4f& worldToCamera);
  void drawShape(render::OffscreenRenderer& renderer, const ViewerState& state, const Eigen::Matrix4f& worldToCamera);

  render::GpuLines grid_, axes_, sensor_;
  render::GpuPointCloud cloud_;
  render::GpuLines objectAxes_;
  std::vector<std::unique_ptr<render::GpuMesh>> meshes_;  // not movable: GL objects
  long sceneVersion_ = -1;
  // Detections: meshes at their poses, axes.
  std::vector<std::unique_ptr<render::GpuMesh>> predictedMeshes_;
  render::GpuLines predictedAxes_;
  long predictionsVersion_ = -1;
  int predictedAxesSelection_ = -1;
  // The shape view's live shape (editor or interpolation): mesh, offset glyphs, SDF slice.
  render::GpuMesh shapeMesh_;
  render::GpuLines shapeOffsets_, canonicalBox_;
  render::GpuPointCloud shapeSlice_;
  const LiveShape* shapeSource_ = nullptr;
  long shapeVersion_ = -1;
  UserMeshLayer userMesh_;  // a user mesh with its fit
  ImageTexture image_, legend_;
  long imageKey_ = -1;
};

}  // namespace dtf::viewer
