#include "nets/training/training_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/text_file.h"
#include "core/training/divergence.h"
#include "core/training/interrupt.h"
#include "core/training/progress_bar.h"

namespace dtf::nets {

CheckpointStore directoryCheckpoint(torch::nn::Module& net, torch::optim::Adam& adam,
                                    const std::filesystem::path& dir, torch::Device device) {
  CheckpointStore store;
  store.save = [&net, &adam, dir](const CheckpointState& state, const std::vector<TrainingLogRow>&) {
    saveTrainingCheckpoint(net, adam, dir, state);
  };
  store.load = [&net, &adam, dir, device]()
      -> std::optional<std::pair<CheckpointState, std::optional<std::vector<TrainingLogRow>>>> {
    auto state = loadTrainingCheckpoint(net, adam, dir, device);
    if (!state) return std::nullopt;
    return std::make_pair(*state, std::optional<std::vector<TrainingLogRow>>());
  };
  store.exists = [dir] { return std::filesystem::exists(dir / "state.json"); };
  store.location = dir.string();
  return store;
}

TrainingLoop::TrainingLoop(torch::optim::Optimizer& optimizer, TrainingLoopSpec spec)
    : optimizer_(optimizer), spec_(std::move(spec)) {}

// The window in a checkpoint: the sums, then the count.
std::vector<double> TrainingLoop::windowState() const {
  std::vector<double> w = sums_;
  w.push_back(static_cast<double>(count_));
  return w;
}

void TrainingLoop::restoreWindow(const std::vector<double>& window) {
  if (window.empty()) return;  // absent in older checkpoints: the window starts empty
  sums_.assign(window.begin(), window.end() - 1);
  count_ = static_cast<int>(window.back());
}

void TrainingLoop::save(int64_t step, double seconds) {
  // Every rank holds the same weights: rank 0 alone writes them.
  if (spec_.group && !spec_.group->isMain()) return;
  if (spec_.checkpoint) spec_.checkpoint->save(CheckpointState{step, seconds, windowState()}, rows_);
}

void TrainingLoop::saveCheckpoint() { save(done_, seconds_); }

TrainingLoopResult TrainingLoop::run(const std::function<StepLoss(const StepContext&)>& stepLoss) {
  TrainingLoopResult result;
  DataParallelGroup* const group = spec_.group && spec_.group->distributed() ? spec_.group.get() : nullptr;
  const bool writes = !group || group->isMain();  // the log, the progress bar, checkpoints
  std::vector<torch::Tensor> parameters;
  for (auto& g : optimizer_.param_groups())
    for (auto& p : g.params()) parameters.push_back(p);
  double secondsBefore = 0;
  bool rowsFromCheckpoint = false;
  // The groups' rates as built, before a checkpoint is loaded: what spec.learningRate scales. (An
  // optimiser's saved state may carry the rate of its last step, already scaled.)
  std::vector<double> baseLr;
  for (auto& group : optimizer_.param_groups()) baseLr.push_back(group.options().get_lr());
  if (spec_.resume && spec_.checkpoint) {
    if (auto loaded = spec_.checkpoint->load()) {
      result.startStep = loaded->first.step;
      secondsBefore = loaded->first.seconds;
      restoreWindow(loaded->first.window);
      if (loaded->second) rows_ = *loaded->second, rowsFromCheckpoint = true;
      if (spec_.progress && writes)
        *spec_.progress << "resuming " << spec_.label << " training at step " << result.startStep << " of "
                        << spec_.steps << "\n";
    }
  }
  if (result.startStep > 0 && !rowsFromCheckpoint && !spec_.logFile.empty() && std::filesystem::exists(spec_.logFile))
    rows_ = readTrainingLog(spec_.logFile, spec_.columns.size(), result.startStep);

  // The same start on every rank whatever each one's initialisation drew (a resumed run loaded
  // the same checkpoint everywhere already).
  if (group) group->broadcastParameters(parameters);
  const CommunicationStats statsBefore = group ? group->stats() : CommunicationStats{};
  std::optional<TrainingProgressBar> bar;
  if (spec_.progress && writes) bar.emplace(spec_.label, static_cast<int>(spec_.steps), *spec_.progress);
  const auto t0 = std::chrono::steady_clock::now();
  auto windowStart = t0;
  auto runSeconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  done_ = result.startStep;
  seconds_ = secondsBefore;
  auto finish = [&](bool stopped, bool interrupted) {
    result.steps = done_;
    result.runSeconds = runSeconds();
    result.seconds = seconds_ = secondsBefore + result.runSeconds;
    result.rows = rows_;
    result.stopped = stopped;
    result.interrupted = interrupted;
    if (stopped) save(done_, seconds_);
    else if (bar) bar->finish(spec_.progressSuffix && !rows_.empty() ? spec_.progressSuffix(rows_.back()) : "");
    if (group) {
      result.communication = group->stats();
      result.communication.calls -= statsBefore.calls, result.communication.bytes -= statsBefore.bytes;
      result.communication.seconds -= statsBefore.seconds;
      const int64_t steps = std::max<int64_t>(1, done_ - result.startStep);
      const CommunicationStats& g = result.gradientCommunication;
      // For the scaling measurements: what a step exchanges, and how long rank 0 waits for it.
      if (spec_.progress && writes)
        *spec_.progress << spec_.label << " data-parallel over " << group->worldSize() << " ranks: gradients "
                        << g.bytes / steps << " bytes in " << g.calls / steps << " all-reduce(s) per step, "
                        << 1000 * g.seconds / steps << " ms per step; all collectives " << 1000 * result.communication.seconds / steps
                        << " ms per step\n";
    }
    return result;
  };
  std::vector<std::pair<std::string, double>> values;
  for (int64_t step = result.startStep; step < spec_.steps; ++step) {
    StepContext context;
    context.step = step;
    for (size_t g = 0; g < baseLr.size(); ++g) {
      const double lr = spec_.learningRate ? spec_.learningRate(step, baseLr[g]) : baseLr[g];
      optimizer_.param_groups()[g].options().set_lr(lr);
      if (g == 0) context.learningRate = lr;
    }
    context.when = spec_.when ? spec_.when(step)
                              : "step " + std::to_string(step + 1) + " of " + std::to_string(spec_.steps);
    context.hint = [this, lr = context.learningRate] {
      const bool have = spec_.checkpoint && spec_.checkpoint->exists();
      return divergenceHint(lr, have ? spec_.checkpoint->location : "");
    };
    StepLoss L = stepLoss(context);
    // Read before the optimiser step: a non-finite loss stops the run with the weights of the last
    // finite step.
    const double loss = L.loss.item<double>();
    // Distributed: one sum over the ranks of the logged values, whether a rank's loss is not
    // finite and whether a rank was interrupted, so that every rank stops at the same step.
    bool interruptedAnywhere = false;
    if (group) {
      std::vector<double> reduced = L.logged;
      reduced.push_back(std::isfinite(loss) ? 0.0 : 1.0);
      reduced.push_back(trainingInterruptRequested() ? 1.0 : 0.0);
      group->allReduceSum(reduced);
      interruptedAnywhere = reduced.back() > 0;
      const double nonFinite = reduced[reduced.size() - 2];
      reduced.resize(L.logged.size());
      L.logged = std::move(reduced);
      if (nonFinite > 0 && std::isfinite(loss))
        throw TrainingDiverged(context.when + ": the loss of " + std::to_string(static_cast<int>(nonFinite)) +
                               " other rank(s) of " + std::to_string(group->worldSize()) + " is not finite (rank " +
                               std::to_string(group->rank()) + " stops with them); " + context.hint());
    }
    if (!std::isfinite(loss)) {
      values.clear();
      for (const auto& [name, t] : L.terms) values.emplace_back(name, t.item<double>());
      values.emplace_back("total", loss);
      checkLossFinite(context.when, values, context.hint());
    }
    optimizer_.zero_grad();
    L.loss.backward();
    if (group) {
      const CommunicationStats before = group->stats();
      group->averageGradients(parameters);
      result.gradientCommunication.calls += group->stats().calls - before.calls;
      result.gradientCommunication.bytes += group->stats().bytes - before.bytes;
      result.gradientCommunication.seconds += group->stats().seconds - before.seconds;
    }
    if (spec_.clipGradNorm > 0) torch::nn::utils::clip_grad_norm_(parameters, spec_.clipGradNorm);
    optimizer_.step();

    if (sums_.size() != L.logged.size()) sums_.assign(L.logged.size(), 0.0), count_ = 0;
    for (size_t i = 0; i < sums_.size(); ++i) sums_[i] += L.logged[i];
    ++count_;
    done_ = step + 1;
    const bool last = done_ == spec_.steps;
    seconds_ = secondsBefore + runSeconds();
    if (done_ % std::max<int64_t>(1, spec_.logEvery) == 0 || last) {
      const auto now = std::chrono::steady_clock::now();
      const double windowSeconds = std::chrono::duration<double>(now - windowStart).count();
      windowStart = now;
      TrainingLogRow row{done_, {}};
      if (spec_.row) {
        row.cells = spec_.row(sums_, count_, context.learningRate, seconds_, windowSeconds);
      } else {
        for (double s : sums_) row.cells.push_back(s / count_);
        row.cells.push_back(context.learningRate);
        row.cells.push_back(seconds_);
      }
      rows_.push_back(std::move(row));
      std::fill(sums_.begin(), sums_.end(), 0.0);
      count_ = 0;
      if (!spec_.logFile.empty() && writes) writeTrainingLog(spec_.logFile, spec_.columns, rows_, spec_.precision);
      if (bar) bar->update(static_cast<int>(done_), spec_.progressSuffix ? spec_.progressSuffix(rows_.back()) : "");
    }
    if (spec_.checkpointEvery > 0 && done_ % spec_.checkpointEvery == 0 && !last) save(done_, seconds_);
    if (spec_.onStep)
      spec_.onStep(StepReport{done_, spec_.steps, L.logged, rows_.empty() ? nullptr : &rows_.back(), seconds_,
                              seconds_ - secondsBefore});
    if (group && group->options().debugKillAfterStep == done_) std::raise(SIGKILL);
    if (spec_.stopAfterStep > 0 && done_ == spec_.stopAfterStep && !last) return finish(true, false);
    if ((group ? interruptedAnywhere : trainingInterruptRequested()) && !last) return finish(true, true);
  }
  return finish(false, false);
}

void writeTrainingLog(const std::filesystem::path& file, const std::vector<std::string>& columns,
                      const std::vector<TrainingLogRow>& rows, int precision) {
  std::ostringstream s;
  s.precision(precision);
  s << "step";
  for (const std::string& c : columns) s << ',' << c;
  s << '\n';
  for (const TrainingLogRow& r : rows) {
    s << r.step;
    for (double v : r.cells) s << ',' << v;
    s << '\n';
  }
  writeBytesAtomically(file, s.str());
}

std::vector<TrainingLogRow> readTrainingLog(const std::filesystem::path& file, size_t columns, int64_t upToStep) {
  std::istringstream in(readWholeFile(file));
  std::vector<TrainingLogRow> rows;
  std::string line;
  std::getline(in, line);  // header
  for (int lineNo = 2; std::getline(in, line); ++lineNo) {
    if (line.empty()) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    TrainingLogRow r;
    r.cells.resize(columns);
    bool ok = static_cast<bool>(s >> r.step);
    for (double& v : r.cells) ok = ok && static_cast<bool>(s >> v);
    if (!ok)
      throw InputError(file.string() + ":" + std::to_string(lineNo),
                       "expected " + std::to_string(columns + 1) + " comma-separated numbers");
    if (r.step <= upToStep) rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace dtf::nets
