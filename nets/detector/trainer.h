// Training of the detector (nets/training/training_loop.h): Adam with cosine decay on random
// batches of a scene folder's frames, the loss log kept in memory and written as CSV, and a
// checkpoint (weights, optimiser state, step, log window) written atomically every
// config.checkpointEvery steps so that a run can be resumed where it stopped.
#pragma once
#include <torch/torch.h>

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "nets/detector/config.h"
#include "nets/detector/dataset.h"
#include "nets/detector/frame_source.h"
#include "nets/detector/network.h"
#include "nets/distributed/data_parallel.h"

namespace dtf::nets {

// One row of the loss log: means over the steps since the previous row.
struct DetectorLogRow {
  int step = 0;
  double total = 0, heatmap = 0, code = 0, seg = 0, learningRate = 0, imagesPerSecond = 0;
};

struct DetectorTrainingOptions {
  torch::Device device = torch::kCPU;
  std::filesystem::path checkpointDir;  // empty: no checkpoints
  bool resume = false;
  // > 0: stop after this step's checkpoint, as a killed run would (tests of resuming; a multiple
  // of the config's checkpointEvery).
  int stopAfterStep = 0;
  std::function<void(int step, int steps, const DetectorLogRow& latest)> onStep;  // after every step
  std::ostream* progress = nullptr;  // a progress bar there, updated at every log row (null: none)
  // Data-parallel training (null: one process), see trainDetector.
  std::shared_ptr<DataParallelGroup> group;
};

struct DetectorTrainingReport {
  int steps = 0, resumedFrom = 0;
  // Ended early by SIGINT/SIGTERM (core/training/interrupt.h) after the checkpoint of step stoppedAt.
  bool interrupted = false;
  int stoppedAt = 0;
  double seconds = 0;  // of this run (not counting a resumed run's earlier part)
  std::vector<DetectorLogRow> log;
};

// Throws TrainingDiverged (core/training/divergence.h) when a loss turns NaN; stops after the step in
// progress, with a checkpoint, when trainingInterruptRequested() (core/training/interrupt.h).
//
// Each step draws the whole batch's frames from the step's generator; frame i's augmentations draw
// from a generator of (seed, step, i). Data-parallel (options.group of N ranks): rank r reads and
// prepares only its shard of the frames (shardOfBatch of batchSize) and backpropagates its share
// of the global loss: the focal loss's sum over the shard divided by the number of keypoints in
// the whole batch, the code loss's weighted sum divided by the whole batch's weight (both
// all-reduced before the loss), the segmentation's mean times shard / batch; times N for the
// engine's mean. The batch norms normalise each shard by its own statistics (as PyTorch's
// DistributedDataParallel without SyncBatchNorm), so N ranks follow one process's loss within a
// batch-norm tolerance; the running statistics saved are rank 0's. Only rank 0 writes files.
DetectorTrainingReport trainDetector(DetectorNet& net, const std::vector<DetectorFrame>& frames,
                                     const DetectorConfig& config, const DetectorTrainingOptions& options);
// The same from any frame source: the batches (and so the losses and weights) depend only on the
// source's size and its frames, not on whether they are held in memory or streamed.
DetectorTrainingReport trainDetector(DetectorNet& net, DetectorFrameSource& frames, const DetectorConfig& config,
                                     const DetectorTrainingOptions& options);

// CSV "step,total,heatmap,code,seg,learning_rate,images_per_second", atomic write; and its reader
// (for resuming). Throws InputError naming the file on a malformed line.
void writeDetectorLog(const std::filesystem::path& file, const std::vector<DetectorLogRow>& rows);
std::vector<DetectorLogRow> readDetectorLog(const std::filesystem::path& file);

// The loss curve PNG of the log: total, heatmap, code and segmentation losses.
void writeDetectorLossCurve(const std::filesystem::path& png, const std::vector<DetectorLogRow>& rows);

// Weights alone (the shipped model), atomic write; the reader checks every tensor's shape.
void saveDetectorWeights(DetectorNet& net, const std::filesystem::path& file);
void loadDetectorWeights(DetectorNet& net, const std::filesystem::path& file, torch::Device device);

}  // namespace dtf::nets
