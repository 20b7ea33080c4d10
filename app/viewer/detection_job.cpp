#include "app/viewer/detection_job.h"

#include <chrono>
#include <cstdio>

#include "app/viewer/frame_list.h"
#include "core/common/error.h"
#include "core/common/shipped_assets.h"
#include "nets/classifier/model_io.h"
#include "nets/field/model_io.h"
#include "nets/pipeline/estimator.h"
#include "nets/pipeline/settings.h"
#include "nets/pose/model_io.h"
#include "nets/training/torch_runtime.h"

namespace dtf::viewer {

struct DetectionJob::Models {
  nets::DetectorModel detector;
  nets::PoseNetwork pose;
  nets::FieldModel field;
  std::shared_ptr<nets::PointClassifier> classifier;  // null without a classifier folder
};

ModelFolders findModelFolders() {
  const std::filesystem::path assets = findShippedAssets();
  if (assets.empty()) return {};
  return modelFoldersIn(assets);
}

ModelFolders modelFoldersIn(const std::filesystem::path& assets) {
  return {assets / "detector", assets / "pose", assets / "field" / "model", assets / "classifier"};
}

std::string missingModels(const ModelFolders& f) {
  if (f.detector.empty()) return "No assets folder found beside the program or the working folder.";
  std::string missing;
  if (!std::filesystem::exists(f.detector / "detector.pt")) missing += " detector (" + f.detector.string() + ")";
  if (!std::filesystem::exists(f.pose / "pose_manifest.json")) missing += " pose (" + f.pose.string() + ")";
  if (!std::filesystem::exists(f.field / "manifest.json")) missing += " field (" + f.field.string() + ")";
  if (!f.classifier.empty() && !std::filesystem::exists(f.classifier / "classifier_manifest.json"))
    missing += " point classifier (" + f.classifier.string() + ")";
  return missing.empty() ? "" : "Detect needs trained models; missing:" + missing + ". See assets/*/COMMAND.md.";
}

DetectionJob::DetectionJob(ModelFolders folders, nets::PipelineSettings settings)
    : folders_(std::move(folders)), settings_(std::move(settings)) {
  settings_.detector = folders_.detector.string();
  settings_.pose = folders_.pose.string();
  settings_.field = folders_.field.string();
  settings_.classifier = folders_.classifier.string();
  if (folders_.classifier.empty()) settings_.pointClassifier = false;
}

DetectionJob::~DetectionJob() { wait(); }

void DetectionJob::wait() {
  if (worker_.joinable()) worker_.join();
}

bool DetectionJob::start(std::shared_ptr<const FrameScene> scene, long sceneVersion, int refineIterations) {
  if (running_ || !scene) return false;
  wait();  // the previous (finished) worker
  running_ = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    progress_ = models_ ? "running the pipeline" : "loading the models";
  }
  worker_ = std::thread(&DetectionJob::work, this, std::move(scene), sceneVersion, refineIterations);
  return true;
}

std::string DetectionJob::progress() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return progress_;
}

std::optional<DetectionOutcome> DetectionJob::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<DetectionOutcome> out = std::move(outcome_);
  outcome_.reset();
  return out;
}

void DetectionJob::work(std::shared_ptr<const FrameScene> scene, long sceneVersion, int refineIterations) {
  DetectionOutcome outcome;
  outcome.sceneVersion = sceneVersion;
  try {
    const auto t0 = std::chrono::steady_clock::now();
    if (!models_) {
      const std::string missing = missingModels(folders_);
      if (!missing.empty()) throw InputError("", missing);
      // One torch thread: the other core keeps the window drawing.
      nets::configureTorchThreads(1);
      models_ = std::make_unique<Models>(Models{
          nets::DetectorModel::load(folders_.detector, torch::kCPU), nets::loadPoseModel(folders_.pose),
          nets::loadFieldModel(folders_.field),
          folders_.classifier.empty() ? nullptr
                                      : std::make_shared<nets::PointClassifier>(nets::loadPointClassifier(folders_.classifier))});
      std::lock_guard<std::mutex> lock(mutex_);
      progress_ = "running the pipeline";
    }
    const auto t1 = std::chrono::steady_clock::now();
    const nets::ResolvedPipelineSettings settings = settingsFor(refineIterations);
    nets::PipelineOptions options = nets::pipelineOptions(settings, models_->field, models_->classifier, categoryShapes_);
    if (options.categoryCheck.shapes) categoryShapes_ = options.categoryCheck.shapes;
    nets::configureDetector(settings, models_->detector);
    // Boxes first: the viewer meshes the objects itself afterwards, one per frame, with the
    // libtorch-free evaluator (shape_actions.h), so the boxes are on screen without waiting.
    options.meshes = false;
    const nets::PipelineResult result =
        nets::runPipeline(models_->detector, models_->pose, models_->field, scene->frame, options);
    for (const nets::PipelineObject& o : result.objects) {
      PredictedObject p;
      p.category = o.category;
      p.detectedCategory = o.detectedCategory;
      p.score = o.score;
      p.detectorScore = o.detectorScore;
      if (o.pointProbabilities) {
        p.pointProbability = (*o.pointProbabilities)[static_cast<size_t>(nets::pointClassIndex(o.category))];
        p.distractorProbability = (*o.pointProbabilities)[nets::kDistractorClass];
      }
      p.pose = o.pose;
      p.deformCode = o.deformCode;
      p.meshPending = true;
      p.points = o.points;
      outcome.objects.push_back(std::move(p));
    }
    for (const nets::PipelineDrop& d : result.dropped) {
      ++(d.distractor ? outcome.droppedAsDistractors : outcome.droppedOther);
      if (d.distractor || d.category == Category::Distractor) continue;
      char score[16];
      std::snprintf(score, sizeof score, "%.2f", d.score);
      outcome.leftOut.push_back(categoryName(d.category) + " " + score + ": " + d.reason);
    }
    matchToGroundTruth(outcome.objects, scene->groundTruth);
    outcome.loadSeconds = std::chrono::duration<double>(t1 - t0).count();
    outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  } catch (const std::exception& e) {
    outcome.error = e.what();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    outcome_ = std::move(outcome);
    progress_.clear();
  }
  running_ = false;
}

}  // namespace dtf::viewer
