// Detect in the viewer: the full pipeline (detector, pose regression, optional refinement, the
// field's meshes) on a worker thread, so the window keeps drawing; the UI polls for the outcome.
// Models are loaded on the worker at the first run and kept.
#pragma once
#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/viewer/frame_scene.h"
#include "app/viewer/predicted_objects.h"
#include "core/field/category_shape_set.h"
#include "nets/pipeline/settings.h"

namespace dtf::viewer {

struct ModelFolders {
  std::filesystem::path detector, pose, field;  // assets/detector, assets/pose, assets/field/model
  std::filesystem::path classifier;             // assets/classifier; empty: Detect runs without it
};
// The shipped models beside the bundled demo (frame_list.h's search); empty paths when not found.
ModelFolders findModelFolders();
// The model folders of an assets folder (ASSETS/detector, ASSETS/pose, ASSETS/field/model,
// ASSETS/classifier).
ModelFolders modelFoldersIn(const std::filesystem::path& assets);
// "" when every folder holds a trained model, else what is missing and how to make it.
std::string missingModels(const ModelFolders& folders);

struct DetectionOutcome {
  long sceneVersion = -1;  // the scene it ran on (a stale outcome is dropped)
  std::vector<PredictedObject> objects;
  std::string error;   // non-empty: the run failed (InputError text)
  double seconds = 0;  // wall time of the run, model loading excluded
  double loadSeconds = 0;
  // Detections the pipeline left out: taken for distractors by the point classifier, or with
  // too few depth points under their mask.
  int droppedAsDistractors = 0, droppedOther = 0;
  // One line per detection of the six categories that got no pose ("mug 0.42: 12 valid depth
  // points under the mask (fewer than 32)"), for the Objects panel: on a real capture's holes an
  // object the detector found must not vanish without a word.
  std::vector<std::string> leftOut;
};

class DetectionJob {
 public:
  // Runs with `settings` (their model folders replaced by `folders`; the point classifier off
  // without a classifier folder), refinement as each start() asks.
  explicit DetectionJob(ModelFolders folders, nets::PipelineSettings settings = {});
  ~DetectionJob();  // waits for a running job
  DetectionJob(const DetectionJob&) = delete;
  DetectionJob& operator=(const DetectionJob&) = delete;

  // Starts a run on `scene` unless one is running (returns false then).
  bool start(std::shared_ptr<const FrameScene> scene, long sceneVersion, int refineIterations);
  // What a run with this many refinement iterations uses.
  nets::ResolvedPipelineSettings settingsFor(int refineIterations) const { return settings_.resolve(refineIterations); }
  bool running() const { return running_; }
  std::string progress() const;  // what the worker is doing
  std::optional<DetectionOutcome> take();  // the finished run's outcome, once
  void wait();                             // blocks until no run is in flight

 private:
  struct Models;
  void work(std::shared_ptr<const FrameScene> scene, long sceneVersion, int refineIterations);

  ModelFolders folders_;
  nets::PipelineSettings settings_;
  std::unique_ptr<Models> models_;
  // The category check's shapes, built with the models and kept: each Detect reuses them.
  std::shared_ptr<const field::CategoryShapeSet> categoryShapes_;
  std::thread worker_;
  std::atomic<bool> running_{false};
  mutable std::mutex mutex_;
  std::string progress_;
  std::optional<DetectionOutcome> outcome_;
};

}  // namespace dtf::viewer
