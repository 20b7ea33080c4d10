// Renders scene views (core/data/scene_layout.h, scene_camera.h) with the project's offscreen
// renderer: one pass fills colour (per-vertex lit colours baked by core/data/scene_shading.h),
// camera-z depth, instance ids and the NOCS map (canonical coordinate + 0.5 as the mesh
// attribute). GPU meshes of the catalog's models are uploaded once and reused for every frame;
// only the per-vertex colours change between views. It is the SceneFrameRenderer that `dtf synth`
// (core/data/scene_synthesizer.h) draws with.
#pragma once
#include <memory>
#include <vector>

#include "core/data/scene_camera.h"
#include "core/data/scene_frame.h"
#include "core/data/scene_frame_renderer.h"
#include "core/data/scene_layout.h"
#include "render/offscreen_renderer.h"

namespace dtf::render {

class SceneRenderer : public SceneFrameRenderer {
 public:
  // Needs the GL context current for its whole life. The catalog must outlive the renderer.
  SceneRenderer(const SceneCatalog& catalog, const CameraIntrinsics& intrinsics);
  ~SceneRenderer() override;

  // The layout to draw next (models from the catalog): computes the view-independent albedos.
  void setLayout(const SceneLayout& layout) override;
  // Renders `view` of the current layout (view.intrinsics must have the constructor's size).
  SceneFrameImages render(const SceneView& view) override;

 private:
  GpuMesh& gpuMesh(const SceneObject& object);

  const SceneCatalog& catalog_;
  OffscreenRenderer renderer_;
  std::vector<std::unique_ptr<GpuMesh>> instanceMeshes_, distractorMeshes_;
  TriangleMesh tableMesh_, floorMesh_;
  GpuMesh table_, floor_;
  SceneLayout layout_;
  std::vector<std::vector<Eigen::Vector3f>> objectAlbedo_;
  std::vector<Eigen::Vector3f> tableAlbedo_, floorAlbedo_;
  // The room around the table (SceneLayout::room), rebuilt per layout; empty when it is off.
  std::vector<RoomSurface> room_;
  std::vector<std::unique_ptr<GpuMesh>> roomMeshes_;
  // The main light's share per vertex (SceneLight::castShadows; empty when off).
  std::vector<std::vector<float>> objectLit_;
  std::vector<float> tableLit_;
};

// The factory synthesizeScenes takes: SceneRenderers, made (and used) where a GL context is current.
SceneFrameRendererFactory openGlSceneRenderers();

}  // namespace dtf::render
