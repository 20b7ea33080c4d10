// Training of the pose regression (paper 3.4): Adam on batches of observed objects (scenes with
// ground-truth masks, plus viewpoint-sampled clouds), the loss a weighted sum of the switchable
// terms of PoseConfig. Writes into outDir: log.csv (one row per logEvery steps), loss_curve.png,
// pose.pt + pose_manifest.json at the end, and checkpoint/ every checkpointEvery steps, from
// which `resume` continues (same steps, same log).
#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/samples/scene_sample_index.h"
#include "nets/distributed/data_parallel.h"
#include "nets/pose/batch.h"
#include "nets/pose/config.h"
#include "nets/pose/network.h"

namespace dtf::nets {

struct PoseTrainerInputs {
  PoseConfig config;
  std::vector<PoseTrainingSample> sceneSamples;  // from the scenes' ground-truth masks
  // Set: the scene samples instead of sceneSamples, each read from its frame when a batch draws it
  // (the same samples, so the same training); it must outlive the training.
  const SceneSampleIndex* sceneIndex = nullptr;
  std::vector<PoseTrainingSample> viewSamples;   // viewpoint sampling (used when the strategy is on)
  std::map<std::string, std::vector<Eigen::Vector3f>> modelPoints;  // canonical, per instance
  Eigen::Matrix<double, 6, 3> meanSizes = Eigen::Matrix<double, 6, 3>::Constant(0.15);
  PoseFieldLink* field = nullptr;  // codes and template net; null: no codes, no L_t-r
  nlohmann::json provenance;       // stored in the manifest's "training" entry (data, field, command)
  // Data-parallel training (null: one process). Every rank draws the step's picks for the whole
  // batch from the step's generator, reads and prepares only its shard (shardOfBatch of the
  // batch; sample i's point subsets draw from a generator of (seed, step, i)) and backpropagates
  // its share of the batch's mean loss (times N: the engine averages gradients); rank 0 writes
  // the files. The PointNet encoder's batch norm uses each shard's own statistics (as
  // DistributedDataParallel without SyncBatchNorm): N ranks follow one process's loss within a
  // batch-norm tolerance; the running statistics saved are rank 0's.
  std::shared_ptr<DataParallelGroup> group;
};

struct PoseLossTerms {
  torch::Tensor total, pose, tr, rotation, translation, size;  // scalars (zeros when off)
};

// The loss of one batch under the config's strategies and weights.
PoseLossTerms computePoseLosses(PoseNetwork& net, const PoseBatch& batch, const PoseConfig& config,
                                const PoseFieldLink* field);

struct PoseTrainingResult {
  int64_t steps = 0;
  double seconds = 0;            // training time, summed over resumed runs
  double firstLoss = 0, lastLoss = 0;  // mean total loss of the first and last logged windows
  // Ended early with a checkpoint at step `steps` and no model: at the config's stopAfterStep, or
  // (interrupted) on SIGINT/SIGTERM (core/training/interrupt.h).
  bool stopped = false, interrupted = false;
};

// The loss curve PNG of a pose training's log.csv (InputError naming the file when unreadable).
void writePoseLossCurve(const std::filesystem::path& logCsv, const std::filesystem::path& png);

// onStep(stepsDone) after every step. Throws TrainingDiverged (core/training/divergence.h) when a loss
// turns NaN.
PoseTrainingResult trainPoseNetwork(const PoseTrainerInputs& inputs, const std::filesystem::path& outDir,
                                    torch::Device device, bool resume, std::ostream& progress,
                                    const std::function<void(int64_t)>& onStep = nullptr);

}  // namespace dtf::nets
