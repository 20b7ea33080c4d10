// What scene synthesis (core/data/scene_synthesizer.h) draws its frames with: a renderer of the
// noise-free images of a scene view. The data generator knows only this interface, so it carries
// no graphics dependency; render::SceneRenderer (render/scene_renderer.h) is the OpenGL one.
#pragma once
#include <functional>
#include <memory>

#include "core/data/scene_camera.h"
#include "core/data/scene_frame.h"
#include "core/data/scene_layout.h"
#include "core/geometry/camera_intrinsics.h"

namespace dtf {

class SceneFrameRenderer {
 public:
  virtual ~SceneFrameRenderer() = default;
  // The layout to draw next (its models from the renderer's catalog).
  virtual void setLayout(const SceneLayout& layout) = 0;
  // The images of `view` of the current layout (view.intrinsics has the renderer's image size).
  virtual SceneFrameImages render(const SceneView& view) = 0;
};

// Makes a renderer of the catalog's models at the intrinsics' image size. The catalog outlives
// the renderer.
using SceneFrameRendererFactory =
    std::function<std::unique_ptr<SceneFrameRenderer>(const SceneCatalog& catalog, const CameraIntrinsics& intrinsics)>;

}  // namespace dtf
