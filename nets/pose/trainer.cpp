#include "nets/pose/trainer.h"

#include <cmath>
#include <random>
#include <sstream>

#include "core/common/error.h"
#include "core/common/text_file.h"
#include "core/data/random.h"
#include "core/training/divergence.h"
#include "core/training/learning_rate.h"
#include "core/training/loss_plot.h"
#include "nets/field/model_io.h"
#include "nets/pose/model_io.h"
#include "nets/training/training_loop.h"

namespace dtf::nets {

namespace {
const std::vector<std::string> kColumns = {"total", "pose", "t_r", "rotation", "translation", "size", "lr", "seconds"};

void writeCurve(const std::filesystem::path& file, const std::vector<TrainingLogRow>& rows) {
  std::vector<LossSeries> series(4);
  series[0].name = "total";
  series[1].name = "pose (Chamfer, m)";
  series[2].name = "t-r (shape inv.)";
  series[3].name = "rotation (L1 + raw)";
  for (const TrainingLogRow& r : rows)
    for (size_t i = 0; i < 4; ++i) {
      series[i].x.push_back(static_cast<double>(r.step));
      series[i].y.push_back(r.cells[i]);
    }
  writeLossCurvePng(file, series, "pose regression training loss");
}

}  // namespace

void writePoseLossCurve(const std::filesystem::path& logCsv, const std::filesystem::path& png) {
  requireRegularFile(logCsv, "training log");
  writeCurve(png, readTrainingLog(logCsv, kColumns.size()));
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
  const size_t sceneCount = in.sceneIndex ? in.sceneIndex->size() : in.sceneSamples.size();
  if (sceneCount == 0 && in.viewSamples.empty()) throw InputError(outDir.string(), "no training samples");
  std::filesystem::create_directories(outDir);
  torch::manual_seed(opt.seed);
  PoseNetwork net(config, in.field ? in.field->templateCodeDim() : 0, in.field ? in.field->deformationCodeDim() : 0);
  torch::Tensor sizes = torch::empty({6, 3});
  for (int c = 0; c < 6; ++c)
    for (int k = 0; k < 3; ++k) sizes[c][k] = static_cast<float>(in.meanSizes(c, k));
  net->setMeanSizes(sizes);
  net->to(device);
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(opt.learningRate));

  // Viewpoint-sampled clouds make up viewFraction of each batch when the strategy is on.
  const bool views = config.strategies.viewpointSampling && !in.viewSamples.empty();
  const bool scenes = sceneCount > 0;
  const int64_t viewPerBatch = !scenes ? opt.batch : views ? std::llround(opt.batch * opt.viewFraction) : 0;
  std::uniform_int_distribution<size_t> pickScene(0, scenes ? sceneCount - 1 : 0);
  std::uniform_int_distribution<size_t> pickView(0, views ? in.viewSamples.size() - 1 : 0);

  TrainingLoopSpec spec =
      cosineScheduleSpec(opt, resume, directoryCheckpoint(*net, optimizer, outDir / "checkpoint", device));
  spec.clipGradNorm = 5.0;
  spec.columns = kColumns;
  spec.logFile = outDir / "log.csv";
  spec.progress = &progress;
  spec.label = "pose";
  spec.progressSuffix = [](const TrainingLogRow& r) {
    std::ostringstream suffix;
    suffix.precision(4);
    suffix << "loss " << r.cells[0] << " pose " << r.cells[1] << " rot " << r.cells[3];
    return suffix.str();
  };
  if (onStep) spec.onStep = [&onStep](const StepReport& s) { onStep(s.done); };
  spec.group = in.group;
  const int ranks = in.group ? in.group->worldSize() : 1;
  if (opt.batch < ranks)
    throw std::invalid_argument("the batch of " + std::to_string(opt.batch) + " is less than the " +
                                std::to_string(ranks) + " processes: every process needs at least one sample");
  const BatchShard shard = in.group ? shardOfBatch(opt.batch, in.group->rank(), ranks) : BatchShard{0, opt.batch};
  TrainingLoop loop(optimizer, std::move(spec));
  net->train();
  const TrainingLoopResult run = loop.run([&](const StepContext& context) {
    std::mt19937 rng = seedStepGenerators(opt.seed, context.step);
    // The whole batch's picks, the same on every rank: views first, then scene samples.
    std::vector<size_t> picks;
    for (int64_t i = 0; i < opt.batch; ++i) picks.push_back(i < viewPerBatch ? pickView(rng) : pickScene(rng));
    std::vector<const PoseTrainingSample*> batch;
    std::vector<std::mt19937> generators;
    std::vector<size_t> streamedPicks, streamedSlots;
    for (int64_t i = shard.begin; i < shard.end; ++i) {
      const size_t pick = picks[static_cast<size_t>(i)];
      generators.emplace_back(static_cast<uint32_t>(
          hashSeeds(static_cast<uint64_t>(opt.seed), static_cast<uint64_t>(context.step), static_cast<uint64_t>(i))));
      if (i < viewPerBatch) {
        batch.push_back(&in.viewSamples[pick]);
      } else if (in.sceneIndex) {
        streamedPicks.push_back(pick);
        streamedSlots.push_back(batch.size());
        batch.push_back(nullptr);
      } else {
        batch.push_back(&in.sceneSamples[pick]);
      }
    }
    // Only this rank's shard is read from the frames.
    const std::vector<PoseTrainingSample> streamed =
        streamedPicks.empty() ? std::vector<PoseTrainingSample>() : in.sceneIndex->load(streamedPicks);
    for (size_t j = 0; j < streamed.size(); ++j) batch[streamedSlots[j]] = &streamed[j];
    PoseBatch b = makePoseBatch(batch, config.points, in.modelPoints, opt.modelPoints, in.field, generators, device);
    PoseLossTerms L;
    try {
      L = computePoseLosses(net, b, config, in.field);
    } catch (const c10::Error& e) {
      // Diverged weights make the rotation head's SVD fail on non-finite values before any loss
      // exists to be checked.
      if (std::string(e.what_without_backtrace()).find("non-finite") == std::string::npos) throw;
      throw TrainingDiverged(context.when + ": the rotation's SVD got non-finite values; " + context.hint());
    }
    if (in.group) {
      // Every term is a mean over the shard's samples (of equal counts per sample): its share of
      // the batch's mean is the shard's mean times shard / batch.
      const double share = static_cast<double>(shard.size()) / static_cast<double>(opt.batch);
      for (torch::Tensor* t : {&L.total, &L.pose, &L.tr, &L.rotation, &L.translation, &L.size}) *t = *t * share;
    }
    return StepLoss{in.group ? L.total * lossScaleForShard(in.group.get()) : L.total,
                    {{"pose (Chamfer)", L.pose},
                     {"t-r", L.tr},
                     {"rotation", L.rotation},
                     {"translation", L.translation},
                     {"size", L.size}},
                    {L.total.item<double>(), L.pose.item<double>(), L.tr.item<double>(), L.rotation.item<double>(),
                     L.translation.item<double>(), L.size.item<double>()}};
  });
  const auto& rows = run.rows;
  if (run.stopped) return stoppedTrainingResult<PoseTrainingResult>(run);
  PoseTrainingResult result;
  result.steps = opt.steps;
  result.seconds = run.seconds;
  if (!rows.empty()) {
    result.firstLoss = rows.front().cells[0];
    result.lastLoss = rows.back().cells[0];
  }
  nlohmann::json training = in.provenance;
  training["steps"] = opt.steps;
  training["seconds"] = result.seconds;
  training["scene_samples"] = sceneCount;
  training["scene_samples_streamed"] = in.sceneIndex != nullptr;
  training["view_samples"] = views ? in.viewSamples.size() : 0;
  training["threads"] = torch::get_num_threads();
  net->eval();
  if (in.group && !in.group->isMain()) return result;  // rank 0 writes the model
  savePoseModel(net, outDir, training);
  loop.saveCheckpoint();
  if (!rows.empty()) writeCurve(outDir / "loss_curve.png", rows);
  return result;
}

}  // namespace dtf::nets
