// The two-stage training of the deformable template field (paper section 3.4):
//   stage 1: T and one code z per instance, clamped L1 to the SDF + code regulariser; then
//            g_i = mean z of category i;
//   stage 2: T, z and g frozen (or T fine-tuned when templateFineTuneLr > 0), D and one code v per
//            instance with L_tdf (clamped L1 of T(p + o, g_i) + ds + ||v||^2) and the regularisers
//            that keep the deformation meaningful: |ds|, ||o||^2, and the finite-difference
//            Jacobian of o (smooth offsets, DIF-Net style).
// Checkpoints every config.checkpointEvery steps (atomic writes), resumable.
#pragma once
#include <torch/torch.h>

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/samples/field_shapes.h"
#include "nets/distributed/data_parallel.h"
#include "nets/field/model.h"

namespace dtf::nets {

struct LossRow {
  int stage = 1;
  int step = 0;          // within the stage, 1-based
  double seconds = 0;    // wall time since the stage began
  double loss = 0;       // total, averaged over the rows' window
  double sdfLoss = 0;    // the clamped L1 part
};

struct TrainingStatus {
  int stage = 1;
  int step = 0, steps = 0;
  double loss = 0;
  double pointsPerSecond = 0;
};

struct FieldTrainingOptions {
  torch::Device device = torch::kCPU;
  std::filesystem::path checkpointDir;  // empty: no checkpoints
  bool resume = false;                  // continue from checkpointDir's checkpoint when there is one
  // > 0: stop after this stage's step stopAfterStep once its checkpoint is written, as a killed
  // run would (tests of resuming; stopAfterStep a multiple of the config's checkpoint_every).
  int stopAfterStage = 0, stopAfterStep = 0;
  std::function<void(const TrainingStatus&)> onStep;  // after every step
  // A progress bar per stage there, updated at every log row (null: none).
  std::ostream* progress = nullptr;
  // Data-parallel training (null: one process): this rank trains on its shard of every step's
  // instances (shardOfBatch of instances_per_step), see trainField.
  std::shared_ptr<DataParallelGroup> group;
};

struct FieldTrainingReport {
  std::vector<LossRow> log;
  double stageSeconds[2] = {0, 0};
  double pointsPerSecond[2] = {0, 0};
  int resumedStage = 0, resumedStep = 0;  // 0 when it started fresh
  bool stopped = false;                   // ended early (stopAfterStep, or interrupted)
  // Ended early by SIGINT/SIGTERM (core/training/interrupt.h) after the checkpoint of stoppedStage's
  // step stoppedStep was written.
  bool interrupted = false;
  int stoppedStage = 0, stoppedStep = 0;
  nlohmann::json toJson() const;  // timings and throughput (for the model manifest)
};

// model's instances must be `shapes` in the same order (names checked). Throws InputError for a
// mismatch or a bad checkpoint, TrainingDiverged (core/training/divergence.h) when a loss turns NaN.
// Stops after the step in progress when trainingInterruptRequested() (core/training/interrupt.h).
//
// Data-parallel (options.group of N ranks): every rank draws the step's whole batch (instances and
// every point's uniform, then the smoothness directions) from the step's seed, as one process
// would, and gathers only its shard's instances. Every term of the loss is a mean over rows of
// equal count per instance, so a rank's share of the global loss is its shard's mean times
// shard / instances_per_step; it backpropagates that times N (lossScaleForShard: the engine
// averages gradients) and logs the share, which the loop sums over the ranks. The step's
// gradient is the single process's up to float-reduction order. instances_per_step must be at
// least N (a rank with no rows would have no gradient to average).
FieldTrainingReport trainField(FieldModel& model, const std::vector<FieldShape>& shapes,
                               const FieldTrainingOptions& options);

// A model with one instance per shape, in order.
FieldModel makeFieldModel(const FieldConfig& config, const std::vector<FieldShape>& shapes);

// Writes the log as CSV: stage,step,seconds,loss,sdf_loss; and reads it back (InputError naming the
// file and line when a line is not five numbers).
void writeLossCsv(const std::filesystem::path& file, const std::vector<LossRow>& log);
std::vector<LossRow> readLossCsv(const std::filesystem::path& file);

// The loss curve PNG of the log: the clamped L1 SDF loss of each stage against the step counted
// across stages.
void writeFieldLossCurve(const std::filesystem::path& png, const std::vector<LossRow>& log);

}  // namespace dtf::nets
