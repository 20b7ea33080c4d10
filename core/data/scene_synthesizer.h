// Writes the scenes of one split in the NOCS layout (docs/ARCHITECTURE.md): for every scene a
// random layout of the split's instances, for every view of it a random camera, rendered, passed
// through the sensor style, and written with the io writer (NNNN_color/depth/mask/coord.png,
// meta.txt, gt.json) plus the folder's intrinsics.json. Frame NNNN = scene * views + view.
// Every random choice comes from (seed, split, scene, view), so the output is byte-identical for
// the same arguments, whatever the number of threads.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/data/scene_camera.h"
#include "core/data/scene_frame_renderer.h"
#include "core/data/scene_layout.h"
#include "core/data/scene_randomization.h"
#include "core/data/sensor_model.h"
#include "core/data/shape_instance.h"

namespace dtf {

struct SceneSynthOptions {
  std::filesystem::path sceneDir;  // e.g. DIR/scenes/train; created when missing
  std::string split = "train";     // mixed into the seeds, so splits differ for one seed
  int scenes = 10;
  int views = 1;                   // camera viewpoints per layout
  std::uint64_t seed = 0;
  SensorStyle style = SensorStyle::Clean;
  SceneRandomization randomization;  // all off: the frames of the plain generator
  int distractorPool = 16;         // distinct distractor shapes per split
  // A `dtf prepare scans` folder (core/data/scanned_models.h), empty for none: its category scans
  // of the split take a category slot with probability scanShare (from the scene's own scan
  // stream), its distractor scans join the distractor pool.
  std::filesystem::path scansDir;
  double scanShare = 0.3;
  int workerThreads = 0;           // sensor noise + PNG encoding + writing; 0: cores - 1 (at least 1)
  SceneLayoutOptions layout;
  SceneCameraOptions camera;
};

struct SceneSynthStats {
  int frames = 0;
  double seconds = 0;   // wall time of the whole call
  double renderSeconds = 0;  // of which spent rendering on the calling thread
};

// `makeRenderer` is called once, on the calling thread, with the split's catalog and
// options.camera.intrinsics; the renderer it returns is used and destroyed on that thread only
// (the workers get its images), so the calling thread must hold what that renderer needs: a
// current GL context for render::openGlSceneRenderers(). progress(done, total) is called from
// the calling thread after every frame. Throws InputError when the folder cannot be written or
// `instances` is empty while objects are requested.
SceneSynthStats synthesizeScenes(const std::vector<ShapeInstance>& instances, const SceneSynthOptions& options,
                                 const SceneFrameRendererFactory& makeRenderer,
                                 const std::function<void(int done, int total)>& progress = {});

// The seed of scene `scene` of `split`, and of one view of it (exposed for tests and tools).
std::uint64_t sceneSeed(std::uint64_t seed, const std::string& split, int scene);
std::uint64_t viewSeed(std::uint64_t sceneSeed, int view);

}  // namespace dtf
