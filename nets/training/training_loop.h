// The training loop every trainer runs: Adam steps from the checkpoint's step (or 0) to the last,
// the learning rate of each step, the loss log (a window of summed step values turned into one
// row every logEvery steps, kept as CSV), the divergence check (core/training/divergence.h), the
// interrupt check (core/training/interrupt.h), periodic checkpoints and the progress bar. The
// trainer gives only the loss of step s, with every random draw seeded by s, so that a resumed
// run (weights, Adam state, log window and rows from the checkpoint) continues exactly as the
// uninterrupted one.
#pragma once
#include <torch/torch.h>

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/training/learning_rate.h"
#include "nets/distributed/data_parallel.h"
#include "nets/training/checkpoint.h"

namespace dtf::nets {

// One row of the loss log: the step it ends (1-based) and its cells in the columns' order: the
// trainer's values, then the learning rate and the wall-clock column.
struct TrainingLogRow {
  int64_t step = 0;
  std::vector<double> cells;
};

// The loss of one step, as the trainer computes it.
struct StepLoss {
  torch::Tensor loss;  // backpropagated
  // Read only when the loss is not finite, to name the term that went wrong: the parts before
  // the total.
  std::vector<std::pair<std::string, torch::Tensor>> terms;
  std::vector<double> logged;  // summed over the log window (TrainingLoopSpec::row turns them into a row)
};

// What the step function is told: the step (0-based), its learning rate, how a divergence message
// names it ("step 5 of 40") and the hint such a message ends with.
struct StepContext {
  int64_t step = 0;
  double learningRate = 0;
  std::string when;
  std::function<std::string()> hint;
};

// After every step: the steps done, the values the step logged, the latest row (null before the
// first), the run's training time summed over resumed runs and that of this run alone.
struct StepReport {
  int64_t done = 0, steps = 0;
  const std::vector<double>& logged;
  const TrainingLogRow* latest;
  double seconds = 0, runSeconds = 0;
};

// Where a trainer keeps its checkpoint (the formats are the trainers' own, so that their
// checkpoints stay readable). load: the state and, when the checkpoint holds them, the log rows;
// nullopt when there is none (then nothing was loaded).
struct CheckpointStore {
  std::function<void(const CheckpointState&, const std::vector<TrainingLogRow>& rows)> save;
  std::function<std::optional<std::pair<CheckpointState, std::optional<std::vector<TrainingLogRow>>>>()> load;
  std::function<bool()> exists;
  std::string location;  // named in the divergence hint once a checkpoint exists
};

// The checkpoint of nets/training/checkpoint.h in dir (model.pt, optimizer.pt, state.json).
CheckpointStore directoryCheckpoint(torch::nn::Module& net, torch::optim::Adam& optimizer,
                                    const std::filesystem::path& dir, torch::Device device);

struct TrainingLoopSpec {
  int64_t steps = 0;
  int64_t logEvery = 1;         // and the last step
  int64_t checkpointEvery = 0;  // 0: no periodic checkpoint
  int64_t stopAfterStep = 0;    // > 0: stop after this step with a checkpoint (tests, --stop-after)
  bool resume = false;
  std::optional<CheckpointStore> checkpoint;  // none: no checkpoints, nothing to resume
  // The learning rate of step s for a parameter group whose rate was baseLr when the optimiser was
  // built (not the rate a loaded checkpoint left in it).
  std::function<double(int64_t step, double baseLr)> learningRate;
  double clipGradNorm = 0;  // > 0: the gradient's norm is clipped to it before each optimiser step
  std::function<std::string(int64_t step)> when;  // default "step <s+1> of <steps>"

  // The log: CSV header (step, then the columns), the precision its numbers are written with, and
  // the file (empty: rows kept in memory only). row(sums, count, learningRate, seconds,
  // windowSeconds) makes a row's cells; by default the window means of the logged values, the
  // rate and seconds.
  std::vector<std::string> columns;
  int precision = 6;
  std::filesystem::path logFile;
  std::function<std::vector<double>(const std::vector<double>& sums, int count, double learningRate, double seconds,
                                    double windowSeconds)>
      row;

  // Progress: a TrainingProgressBar on this stream updated at every row (null: none), its label,
  // and the text after its counter (the last row's on the finished bar).
  std::ostream* progress = nullptr;
  std::string label;
  std::function<std::string(const TrainingLogRow&)> progressSuffix;
  std::function<void(const StepReport&)> onStep;

  // Data-parallel training (nets/distributed/data_parallel.h); null or a group of one: a single
  // process. With one: rank 0's parameters are broadcast after resume; after each backward the
  // gradients are averaged over the ranks (before clipping and the step); every StepLoss::logged
  // value is SUMMED over the ranks before it enters the window, so a trainer logs its shard's
  // share (shardShare()) and rank 0's log is the global one; a non-finite loss on any rank stops
  // every rank; only rank 0 writes the log, the progress bar and checkpoints (every rank loads
  // the same checkpoint on resume, so the checkpoint folder must be shared or copied).
  std::shared_ptr<DataParallelGroup> group;
};

// The loop's schedule from a trainer's options with the members of the configs' "training"
// section (core/training/schedule_fields.h): steps, logEvery, checkpointEvery, stopAfterStep and
// a cosine decay from learningRate to learningRateFinal.
template <typename Schedule>
TrainingLoopSpec cosineScheduleSpec(const Schedule& schedule, bool resume, std::optional<CheckpointStore> checkpoint) {
  TrainingLoopSpec spec;
  spec.steps = schedule.steps;
  spec.logEvery = schedule.logEvery;
  spec.checkpointEvery = schedule.checkpointEvery;
  spec.stopAfterStep = schedule.stopAfterStep;
  spec.resume = resume;
  spec.checkpoint = std::move(checkpoint);
  spec.learningRate = [first = schedule.learningRate, last = schedule.learningRateFinal,
                       steps = schedule.steps](int64_t step, double) {
    return cosineLearningRate(first, last, steps, step);
  };
  return spec;
}

// The generators of one step, seeded by the run's seed and the step number (torch's global one
// and the returned one): a run resumed from a checkpoint draws what the uninterrupted one drew.
inline std::mt19937 seedStepGenerators(uint64_t seed, int64_t step) {
  torch::manual_seed(seed * 104729 + static_cast<uint64_t>(step));
  return std::mt19937(static_cast<uint32_t>(seed * 7919 + static_cast<uint64_t>(step)));
}

struct TrainingLoopResult {
  int64_t startStep = 0;  // the checkpoint's step the run resumed from (0: fresh)
  int64_t steps = 0;      // steps done when it ended
  double seconds = 0;     // training time summed over resumed runs
  double runSeconds = 0;  // this run's alone
  std::vector<TrainingLogRow> rows;
  // Ended before the last step with a checkpoint: at stopAfterStep, or (interrupted) on
  // SIGINT/SIGTERM.
  bool stopped = false, interrupted = false;
  // Data-parallel: this run's collectives, all of them and the gradients' alone.
  CommunicationStats communication, gradientCommunication;
};

// A trainer's result for a run that ended early with a checkpoint (stopped or interrupted): its
// step count, time and the first and last logged losses (the first column of the log).
template <typename Result>
Result stoppedTrainingResult(const TrainingLoopResult& run) {
  Result stopped;
  stopped.steps = run.steps;
  stopped.seconds = run.seconds;
  stopped.stopped = true;
  stopped.interrupted = run.interrupted;
  if (!run.rows.empty()) stopped.firstLoss = run.rows.front().cells[0], stopped.lastLoss = run.rows.back().cells[0];
  return stopped;
}

class TrainingLoop {
 public:
  // The optimiser holds the parameters trained (and what a checkpoint saves of it).
  TrainingLoop(torch::optim::Optimizer& optimizer, TrainingLoopSpec spec);
  // Resumes (spec.resume and a checkpoint there), then runs the remaining steps. Throws
  // TrainingDiverged (core/training/divergence.h) when the loss turns non-finite, before that
  // step changed the weights.
  TrainingLoopResult run(const std::function<StepLoss(const StepContext&)>& step);
  // A checkpoint of the state where run() ended (the trainers write one after the model).
  void saveCheckpoint();
  const std::vector<TrainingLogRow>& rows() const { return rows_; }

 private:
  std::vector<double> windowState() const;
  void restoreWindow(const std::vector<double>& window);
  void save(int64_t step, double seconds);

  torch::optim::Optimizer& optimizer_;
  TrainingLoopSpec spec_;
  std::vector<TrainingLogRow> rows_;
  std::vector<double> sums_;
  int count_ = 0;
  int64_t done_ = 0;
  double seconds_ = 0;
};

// The log CSV: "step,<columns>" and one line per row; the reader throws InputError naming the
// file and line when a line is not 1 + columns numbers, and keeps the rows up to upToStep.
void writeTrainingLog(const std::filesystem::path& file, const std::vector<std::string>& columns,
                      const std::vector<TrainingLogRow>& rows, int precision);
std::vector<TrainingLogRow> readTrainingLog(const std::filesystem::path& file, size_t columns,
                                            int64_t upToStep = std::numeric_limits<int64_t>::max());

}  // namespace dtf::nets
