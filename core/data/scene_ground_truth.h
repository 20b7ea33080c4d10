// The annotations of one rendered view: meta.txt entries for every placed object (distractors
// with class 0, as in the NOCS data) and gt.json objects for the category instances that are
// seen, with the pose in the `dtf metrics` format and handle_visible decided from the render.
#pragma once
#include <vector>

#include "core/data/scene_camera.h"
#include "core/data/scene_frame.h"
#include "core/data/scene_layout.h"
#include "core/io/gt_object.h"
#include "core/io/meta_file.h"

namespace dtf {

struct SceneGroundTruthOptions {
  // A category instance with fewer visible pixels stays in the mask and meta.txt but not in
  // gt.json (nothing can detect it; NOCS's loaders drop such instances too).
  int minVisiblePixels = 32;
  // A mug's handle counts as visible when at least this many of its pixels show the handle part
  // (the part of the instance's canonical coordinate at the pixel, from the NOCS map).
  int minHandlePixels = 20;
};

struct SceneGroundTruth {
  std::vector<MetaEntry> meta;
  std::vector<GtObject> objects;
};

// Object -> camera pose of a placed object: R = R_wc R_yaw, t = R_wc position + t_wc, metric size.
ObjectPose objectPoseInCamera(const SceneCatalog& catalog, const SceneObject& object, const SceneView& view);

SceneGroundTruth sceneGroundTruth(const SceneCatalog& catalog, const SceneLayout& layout, const SceneView& view,
                                  const SceneFrameImages& images, const SceneGroundTruthOptions& options = {});

}  // namespace dtf
