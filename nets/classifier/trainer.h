// Training of the point classifier: Adam on category-balanced batches of ground-truth object
// clouds, each spoiled like a detector mask (nets/classifier/augmentation.h), cross-entropy loss.
// Writes into outDir: log.csv (one row per logEvery steps), loss_curve.png, the model
// (nets/classifier/model_io.h) at the end, and checkpoint/ every checkpointEvery steps, from which
// `resume` continues (same steps, same log).
#pragma once
#include <array>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/samples/pose_sample.h"
#include "core/samples/scene_sample_index.h"
#include "nets/classifier/network.h"
#include "nets/distributed/data_parallel.h"

namespace dtf::nets {

// confusion[t][p]: clouds of true class t (kCategories order, then the distractor class) called p.
struct ClassifierScore {
  int classes = 6;  // rows and columns in use: 6, or 7 with the distractor class
  std::array<std::array<int, 7>, 7> confusion{};
  int total() const;
  double accuracy() const;
  nlohmann::json toJson() const;
};

// The classifier on every sample, each spoiled once with a generator seeded by `seed`.
ClassifierScore scoreClassifier(PointClassifier& net, const std::vector<PoseTrainingSample>& samples, uint32_t seed);

struct PointClassifierTrainingResult {
  int64_t steps = 0;
  double seconds = 0;  // summed over resumed runs
  double firstLoss = 0, lastLoss = 0;
  ClassifierScore validation;  // on the validation samples (empty when none)
  // Ended early with a checkpoint at step `steps` and no model: at the config's stopAfterStep, or
  // (interrupted) on SIGINT/SIGTERM (core/training/interrupt.h).
  bool stopped = false, interrupted = false;
};

// The name of class index i: a category's, or "distractor" for kDistractorClass.
const std::string& pointClassName(int i);

// provenance goes into the manifest's "training" entry (data, command). Throws InputError when
// a class has no training sample (a balanced batch needs all six, or seven). Samples of
// Category::Distractor train the distractor class when the config has it and are skipped otherwise.
// The loss curve PNG of a point-classifier training's log.csv (InputError naming the file when
// unreadable).
void writePointClassifierLossCurve(const std::filesystem::path& logCsv, const std::filesystem::path& png);

// onStep(stepsDone) after every step. Throws TrainingDiverged (core/training/divergence.h) when the
// loss turns NaN.
//
// Each step draws, from the step's generator, the class, the cloud and the neighbour of every one
// of the batch's clouds; the spoiling and resampling of cloud i draw from a generator of its own
// (seed, step, i), so that a cloud does not depend on which process prepares it.
// Data-parallel (group of N ranks, null: one process): rank r fetches and prepares only its shard
// (shardOfBatch of the batch) and backpropagates its share of the global mean cross-entropy
// (shard mean x shard / batch, times N for the engine's mean); only rank 0 writes files. The
// encoder's batch norm normalises each rank's shard by its own statistics (as PyTorch's
// DistributedDataParallel without SyncBatchNorm), so N ranks follow the single process's loss
// within a batch-norm tolerance, not to float rounding; the running statistics saved are rank 0's.
PointClassifierTrainingResult trainPointClassifier(const PointClassifierConfig& config,
                                                   const std::vector<PoseTrainingSample>& train,
                                                   const std::vector<PoseTrainingSample>& validation,
                                                   const std::filesystem::path& outDir, torch::Device device,
                                                   bool resume, std::ostream& progress,
                                                   const nlohmann::json& provenance = nullptr,
                                                   const std::function<void(int64_t)>& onStep = nullptr,
                                                   std::shared_ptr<DataParallelGroup> group = nullptr);
// The same with the training clouds read from their frames as the batches draw them (the index's
// samples, so the same training as with them in memory).
PointClassifierTrainingResult trainPointClassifier(const PointClassifierConfig& config, const SceneSampleIndex& train,
                                                   const std::vector<PoseTrainingSample>& validation,
                                                   const std::filesystem::path& outDir, torch::Device device,
                                                   bool resume, std::ostream& progress,
                                                   const nlohmann::json& provenance = nullptr,
                                                   const std::function<void(int64_t)>& onStep = nullptr,
                                                   std::shared_ptr<DataParallelGroup> group = nullptr);

}  // namespace dtf::nets
