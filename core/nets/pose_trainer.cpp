#include "core/nets/pose_trainer.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/text_file.h"
#include "core/nets/field_model_io.h"
#include "core/nets/pose_model_io.h"
#include "core/nets/training_checkpoint.h"
#include "core/nets/training_divergence.h"
#include "core/nets/training_interrupt.h"
#include "core/nets/training_loss_plot.h"
#include "core/nets/training_progress_bar.h"

namespace dtf::nets {

namespace {
const char* kCsvHeader = "step,total,pose,t_r,rotation,translation,size,lr,seconds";

struct LogRow {
  int64_t step;
  double total, pose, tr, rotation, translation, size, lr, seconds;
};

std::string csvLine(const LogRow& r) {
  std::ostringstream s;
  s.precision(6);
  s << r.step << ',' << r.total << ',' << r.pose << ',' << r.tr << ',' << r.rotation << ',' << r.translation << ','
    << r.size << ',' << r.lr << ',' << r.seconds;
  return s.str();
}

std::vector<LogRow> readLog(const std::filesystem::path& file, int64_t upToStep) {
  std::vector<LogRow> rows;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    LogRow r{};
    char c;
    std::istringstream s(line);
    if (s >> r.step >> c >> r.total >> c >> r.pose >> c >> r.tr >> c >> r.rotation >> c >> r.translation >> c >>
        r.size >> c >> r.lr >> c >> r.seconds)
      if (r.step <= upToStep) rows.push_back(r);
  }
  return rows;
}

void writeLog(const std::filesystem::path& file, const std::vector<LogRow>& rows) {
  std::string text = std::string(kCsvHeader) + "\n";
  for (const LogRow& r : rows) text += csvLine(r) + "\n";
  writeBytesAtomically(file, text);
}

void writeCurve(const std::filesystem::path& file, const std::vector<LogRow>& rows) {
  std::vector<LossSeries> series(4);
  series[0].name = "total";
  series[1].name = "pose (Chamfer, m)";
  series[2].name = "t-r (shape inv.)";
  series[3].name = "rotation (L1 + raw)";
  for (const LogRow& r : rows) {
    double v[4] = {r.total, r.pose, r.tr, r.rotation};
    for (int i = 0; i < 4; ++i) {
      series[i].x.push_back(static_cast<double>(r.step));
      series[i].y.push_back(v[i]);
    }
  }
  writeLossCurvePng(file, series, "pose regression training loss");
}

}  // namespace

void writePoseLossCurve(const std::filesystem::path& logCsv, const std::filesystem::path& png) {
  requireRegularFile(logCsv, "training log");
  writeCurve(png, readLog(logCsv, std::numeric_limits<int64_t>::max()));
}

PoseLossTerms computePoseLosses(PoseNetwork& net, const PoseBatch& b, const PoseConfig& config,
                                const PoseFieldLink* field) {
  const PoseStrategies& s = config.strategies;
  const bool codes = s.useCodes && field;
  PoseOutput out = net->forward(b.points, b.category, codes ? b.g : torch::Tensor(), codes ? b.v : torch::Tensor());
  torch::Tensor zero = torch::zeros({}, b.points.options());
  PoseLossTerms L{zero, zero, zero, zero, zero, zero};
  // Translation and size errors in units of the category's mean diagonal, so that every category
  // weighs the same.
  torch::Tensor diag = net->meanSizes().index_select(0, b.category).norm(2, 1).clamp_min(1e-3);
  if (s.poseChamfer) L.pose = poseChamferLoss(b.modelPoints, b.R, b.t, b.size, out.R, out.t, out.size);
  if (s.directLoss) {
    L.rotation = rotationL1Loss(b.R, out.R, b.symmetric) + rawRotationLoss(b.R, out.nine, b.symmetric);
    L.translation = ((out.t - b.t).abs().sum(1) / diag).mean();
    L.size = ((out.size - b.size).abs().sum(1) / diag).mean();
  }
  if (s.shapeInvariant && field && b.g.defined()) {
    torch::Tensor shift = net->projectRotationFeature(out.fr);
    L.tr = shapeInvariantLoss(field->templateSdf, b.templatePoints, b.R, b.g, shift);
  }
  const PoseLossWeights& w = config.weights;
  L.total = w.pose * L.pose + w.tr * L.tr + w.rotation * L.rotation + w.translation * L.translation + w.size * L.size;
  return L;
}

PoseTrainingResult trainPoseNetwork(const PoseTrainerInputs& in, const std::filesystem::path& outDir,
                                    torch::Device device, bool resume, std::ostream& progress,
                                    const std::function<void(int64_t)>& onStep) {
  const PoseConfig& config = in.config;
  const PoseTrainingOptions& opt = config.training;
  if (in.sceneSamples.empty() && in.viewSamples.empty()) throw InputError(outDir.string(), "no training samples");
  std::filesystem::create_directories(outDir);
  torch::manual_seed(opt.seed);
  PoseNetwork net(config, in.field ? in.field->templateCodeDim() : 0, in.field ? in.field->deformationCodeDim() : 0);
  torch::Tensor sizes = torch::empty({6, 3});
  for (int c = 0; c < 6; ++c)
    for (int k = 0; k < 3; ++k) sizes[c][k] = static_cast<float>(in.meanSizes(c, k));
  net->setMeanSizes(sizes);
  net->to(device);
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(opt.learningRate));

  const std::filesystem::path ckpt = outDir / "checkpoint";
  int64_t start = 0;
  double secondsBefore = 0;
  std::vector<LogRow> rows;
  LogRow window{};  // sums over the log window in progress
  int windowCount = 0;
  if (resume) {
    if (auto state = loadTrainingCheckpoint(*net, optimizer, ckpt, device)) {
      start = state->step;
      secondsBefore = state->seconds;
      rows = readLog(outDir / "log.csv", start);
      if (state->window.size() == 7) {
        const auto& w = state->window;
        window = LogRow{0, w[0], w[1], w[2], w[3], w[4], w[5], 0, 0};
        windowCount = static_cast<int>(w[6]);
      }
      progress << "resuming pose training at step " << start << " of " << opt.steps << "\n";
    }
  }

  // Viewpoint-sampled clouds make up viewFraction of each batch when the strategy is on.
  const bool views = config.strategies.viewpointSampling && !in.viewSamples.empty();
  const bool scenes = !in.sceneSamples.empty();
  const int64_t viewPerBatch = !scenes ? opt.batch : views ? std::llround(opt.batch * opt.viewFraction) : 0;
  std::uniform_int_distribution<size_t> pickScene(0, scenes ? in.sceneSamples.size() - 1 : 0);
  std::uniform_int_distribution<size_t> pickView(0, views ? in.viewSamples.size() - 1 : 0);

  TrainingProgressBar bar("pose", static_cast<int>(opt.steps), progress);
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return secondsBefore + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  auto checkpoint = [&](int64_t stepsDone) {
    saveTrainingCheckpoint(*net, optimizer, ckpt,
                           {stepsDone, elapsed(),
                            {window.total, window.pose, window.tr, window.rotation, window.translation, window.size,
                             static_cast<double>(windowCount)}});
  };
  auto stopEarly = [&](int64_t stepsDone, bool interrupted) {
    checkpoint(stepsDone);
    PoseTrainingResult stopped;
    stopped.steps = stepsDone;
    stopped.seconds = elapsed();
    stopped.stopped = true;
    stopped.interrupted = interrupted;
    if (!rows.empty()) stopped.firstLoss = rows.front().total, stopped.lastLoss = rows.back().total;
    return stopped;
  };
  net->train();
  for (int64_t step = start; step < opt.steps; ++step) {
    // Every random draw of a step comes from generators seeded by the step number, so a run
    // resumed from a checkpoint (weights and Adam state) continues exactly as the uninterrupted one.
    std::mt19937 rng(static_cast<uint32_t>(opt.seed * 7919 + step));
    torch::manual_seed(static_cast<uint64_t>(opt.seed) * 104729 + static_cast<uint64_t>(step));
    const double lr = cosineLearningRate(opt.learningRate, opt.learningRateFinal, opt.steps, step);
    for (auto& group : optimizer.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
    std::vector<const PoseTrainingSample*> batch;
    for (int64_t i = 0; i < opt.batch; ++i)
      batch.push_back(i < viewPerBatch ? &in.viewSamples[pickView(rng)] : &in.sceneSamples[pickScene(rng)]);
    PoseBatch b = makePoseBatch(batch, config.points, in.modelPoints, opt.modelPoints, in.field, rng, device);
    const std::string when = "step " + std::to_string(step + 1) + " of " + std::to_string(opt.steps);
    auto hint = [&] { return divergenceHint(lr, std::filesystem::exists(ckpt / "state.json") ? ckpt.string() : ""); };
    PoseLossTerms L;
    try {
      L = computePoseLosses(net, b, config, in.field);
    } catch (const c10::Error& e) {
      // Diverged weights make the rotation head's SVD fail on non-finite values before any loss
      // exists to be checked.
      if (std::string(e.what_without_backtrace()).find("non-finite") == std::string::npos) throw;
      throw TrainingDiverged(when + ": the rotation's SVD got non-finite values; " + hint());
    }
    // Read before the optimiser step: a non-finite loss stops the run with the weights of the last
    // finite step.
    const double total = L.total.item<double>(), pose = L.pose.item<double>(), tr = L.tr.item<double>(),
                 rotation = L.rotation.item<double>(), translation = L.translation.item<double>(),
                 size = L.size.item<double>();
    if (!std::isfinite(total))
      checkLossFinite(when,
                      {{"pose (Chamfer)", pose}, {"t-r", tr}, {"rotation", rotation}, {"translation", translation},
                       {"size", size}, {"total", total}},
                      hint());
    optimizer.zero_grad();
    L.total.backward();
    torch::nn::utils::clip_grad_norm_(net->parameters(), 5.0);
    optimizer.step();

    window.total += total;
    window.pose += pose;
    window.tr += tr;
    window.rotation += rotation;
    window.translation += translation;
    window.size += size;
    ++windowCount;
    const bool last = step + 1 == opt.steps;
    if ((step + 1) % opt.logEvery == 0 || last) {
      const double n = windowCount;
      LogRow r{step + 1, window.total / n, window.pose / n, window.tr / n, window.rotation / n,
               window.translation / n, window.size / n, lr, elapsed()};
      rows.push_back(r);
      window = LogRow{};
      windowCount = 0;
      writeLog(outDir / "log.csv", rows);
      std::ostringstream suffix;
      suffix.precision(4);
      suffix << "loss " << r.total << " pose " << r.pose << " rot " << r.rotation;
      bar.update(static_cast<int>(step + 1), suffix.str());
    }
    if ((step + 1) % opt.checkpointEvery == 0 && !last) checkpoint(step + 1);
    if (onStep) onStep(step + 1);
    if (opt.stopAfterStep > 0 && step + 1 == opt.stopAfterStep && !last) return stopEarly(step + 1, false);
    if (trainingInterruptRequested() && !last) return stopEarly(step + 1, true);
  }
  bar.finish();
  PoseTrainingResult result;
  result.steps = opt.steps;
  result.seconds = elapsed();
  if (!rows.empty()) {
    result.firstLoss = rows.front().total;
    result.lastLoss = rows.back().total;
  }
  nlohmann::json training = in.provenance;
  training["steps"] = opt.steps;
  training["seconds"] = result.seconds;
  training["scene_samples"] = in.sceneSamples.size();
  training["view_samples"] = views ? in.viewSamples.size() : 0;
  training["threads"] = torch::get_num_threads();
  net->eval();
  savePoseModel(net, outDir, training);
  saveTrainingCheckpoint(*net, optimizer, ckpt, {opt.steps, result.seconds, {}});
  if (!rows.empty()) writeCurve(outDir / "loss_curve.png", rows);
  return result;
}

}  // namespace dtf::nets
