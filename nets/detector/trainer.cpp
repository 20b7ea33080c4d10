#include "nets/detector/trainer.h"

#include <algorithm>
#include <iomanip>
#include <random>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/data/random.h"
#include "core/training/learning_rate.h"
#include "core/training/loss_plot.h"
#include "nets/detector/losses.h"
#include "nets/training/training_loop.h"

namespace dtf::nets {
namespace {

const char* kCheckpointName = "detector_checkpoint.pt";
const char* kLogName = "training_log.csv";

const std::vector<std::string> kColumns = {"total", "heatmap", "code", "seg", "learning_rate", "images_per_second"};

std::vector<TrainingLogRow> toTrainingRows(const std::vector<DetectorLogRow>& rows) {
  std::vector<TrainingLogRow> out;
  for (const auto& r : rows) out.push_back({r.step, {r.total, r.heatmap, r.code, r.seg, r.learningRate, r.imagesPerSecond}});
  return out;
}

DetectorLogRow toDetectorRow(const TrainingLogRow& r) {
  const auto& c = r.cells;
  return {static_cast<int>(r.step), c[0], c[1], c[2], c[3], c[4], c[5]};
}

// The loss log's window in progress (sums of the steps since its last row and their count) is kept
// in the checkpoint so that a run interrupted between two rows logs the row as the uninterrupted one.
void saveCheckpoint(DetectorNet& net, torch::optim::Adam& optimizer, int64_t step, const std::vector<double>& window,
                    const std::filesystem::path& file) {
  torch::serialize::OutputArchive archive, netArchive, optArchive;
  net->save(netArchive);
  optimizer.save(optArchive);
  archive.write("net", netArchive);
  archive.write("optimizer", optArchive);
  archive.write("step", torch::tensor(step));
  archive.write("window", torch::tensor(window, torch::kDouble));
  writeFileAtomically(file, [&](const std::filesystem::path& tmp) { archive.save_to(tmp.string()); });
}

CheckpointState loadCheckpoint(DetectorNet& net, torch::optim::Adam& optimizer, const std::filesystem::path& file,
                               torch::Device device) {
  try {
    torch::serialize::InputArchive archive, netArchive, optArchive;
    archive.load_from(file.string(), device);
    archive.read("net", netArchive);
    net->load(netArchive);
    archive.read("optimizer", optArchive);
    optimizer.load(optArchive);
    torch::Tensor step;
    archive.read("step", step);
    CheckpointState state;
    state.step = step.item<int64_t>();
    torch::Tensor window;
    if (archive.try_read("window", window) && window.numel() == 5) {  // absent in older checkpoints
      window = window.to(torch::kCPU, torch::kDouble).contiguous();
      state.window.assign(window.data_ptr<double>(), window.data_ptr<double>() + 5);
    }
    return state;
  } catch (const c10::Error& e) {
    throw InputError(file.string(), std::string("not a detector checkpoint of this configuration: ") + e.what_without_backtrace());
  }
}

}  // namespace

void writeDetectorLog(const std::filesystem::path& file, const std::vector<DetectorLogRow>& rows) {
  writeTrainingLog(file, kColumns, toTrainingRows(rows), 8);
}

std::vector<DetectorLogRow> readDetectorLog(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw InputError(file.string(), "cannot open the training log");
  std::vector<DetectorLogRow> rows;
  for (const auto& r : readTrainingLog(file, kColumns.size())) rows.push_back(toDetectorRow(r));
  return rows;
}

void writeDetectorLossCurve(const std::filesystem::path& png, const std::vector<DetectorLogRow>& rows) {
  std::vector<LossSeries> series(4);
  series[0].name = "total";
  series[1].name = "heatmap (focal)";
  series[2].name = "code (L2)";
  series[3].name = "segmentation (BCE)";
  for (const auto& r : rows) {
    const double v[4] = {r.total, r.heatmap, r.code, r.seg};
    for (int i = 0; i < 4; ++i) series[i].x.push_back(r.step), series[i].y.push_back(v[i]);
  }
  writeLossCurvePng(png, series, "detector training loss");
}

void saveDetectorWeights(DetectorNet& net, const std::filesystem::path& file) {
  torch::serialize::OutputArchive archive;
  net->save(archive);
  writeFileAtomically(file, [&](const std::filesystem::path& tmp) { archive.save_to(tmp.string()); });
}

void loadDetectorWeights(DetectorNet& net, const std::filesystem::path& file, torch::Device device) {
  if (!std::filesystem::exists(file)) throw InputError(file.string(), "no such weights file");
  // Module::load replaces each tensor with the stored one whatever its shape, so the shapes the
  // config gives are recorded first and compared after.
  std::vector<std::pair<std::string, std::vector<int64_t>>> expected;
  for (const auto& p : net->named_parameters()) expected.emplace_back(p.key(), p.value().sizes().vec());
  for (const auto& b : net->named_buffers()) expected.emplace_back(b.key(), b.value().sizes().vec());
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(file.string(), device);
  } catch (const c10::Error& e) {
    throw InputError(file.string(), std::string("cannot read the weights (truncated, or not a torch file): ") +
                                        e.what_without_backtrace());
  }
  try {
    net->load(archive);  // throws on a missing tensor
  } catch (const c10::Error& e) {
    throw InputError(file.string(), std::string("weights do not fit this detector configuration: ") +
                                        e.what_without_backtrace());
  }
  auto params = net->named_parameters();
  auto buffers = net->named_buffers();
  for (const auto& [name, sizes] : expected) {
    const torch::Tensor* t = params.find(name) ? params.find(name) : buffers.find(name);
    if (!t || t->sizes().vec() != sizes)
      throw InputError(file.string(), "tensor '" + name + "' has another shape than the detector config gives");
  }
  net->to(device);
}

DetectorTrainingReport trainDetector(DetectorNet& net, const std::vector<DetectorFrame>& frames,
                                     const DetectorConfig& config, const DetectorTrainingOptions& options) {
  InMemoryFrameSource source(frames);
  return trainDetector(net, source, config, options);
}

DetectorTrainingReport trainDetector(DetectorNet& net, DetectorFrameSource& frames, const DetectorConfig& config,
                                     const DetectorTrainingOptions& options) {
  if (frames.size() == 0) throw std::invalid_argument("trainDetector: no frames");
  net->to(options.device);
  net->train();
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(config.learningRate));
  const bool checkpoints = !options.checkpointDir.empty();
  const auto checkpointFile = options.checkpointDir / kCheckpointName;
  if (checkpoints && (!options.group || options.group->isMain())) std::filesystem::create_directories(options.checkpointDir);

  const int ranks = options.group ? options.group->worldSize() : 1;
  if (config.batchSize < ranks)
    throw std::invalid_argument("batchSize " + std::to_string(config.batchSize) + " is less than the " +
                                std::to_string(ranks) + " processes: every process needs at least one frame");
  const BatchShard shard =
      options.group ? shardOfBatch(config.batchSize, options.group->rank(), ranks) : BatchShard{0, config.batchSize};
  TrainingLoopSpec spec;
  spec.group = options.group;
  spec.steps = config.steps;
  spec.logEvery = config.logEvery;
  spec.checkpointEvery = config.checkpointEvery;
  spec.stopAfterStep = options.stopAfterStep;
  spec.resume = options.resume;
  if (checkpoints) {
    CheckpointStore store;
    store.save = [&](const CheckpointState& state, const std::vector<TrainingLogRow>&) {
      saveCheckpoint(net, optimizer, state.step, state.window, checkpointFile);
    };
    store.load = [&]() -> std::optional<std::pair<CheckpointState, std::optional<std::vector<TrainingLogRow>>>> {
      if (!std::filesystem::exists(checkpointFile)) return std::nullopt;
      return std::make_pair(loadCheckpoint(net, optimizer, checkpointFile, options.device),
                            std::optional<std::vector<TrainingLogRow>>());
    };
    store.exists = [checkpointFile] { return std::filesystem::exists(checkpointFile); };
    store.location = checkpointFile.string();
    spec.checkpoint = std::move(store);
    spec.logFile = options.checkpointDir / kLogName;
  }
  spec.learningRate = [&config](int64_t step, double) {
    // A one-step run trains at the final rate.
    return config.steps > 1 ? cosineLearningRate(config.learningRate, config.learningRate * config.learningRateFinalFactor,
                                                 config.steps, step)
                            : config.learningRate * config.learningRateFinalFactor;
  };
  spec.columns = kColumns;
  spec.precision = 8;
  spec.row = [&config](const std::vector<double>& sums, int count, double lr, double, double windowSeconds) {
    std::vector<double> cells;
    for (double s : sums) cells.push_back(s / count);
    cells.push_back(lr);
    cells.push_back(windowSeconds > 0 ? count * config.batchSize / windowSeconds : 0);
    return cells;
  };
  spec.progress = options.progress;
  spec.label = "detector";
  spec.progressSuffix = [](const TrainingLogRow& row) {
    const DetectorLogRow r = toDetectorRow(row);
    std::ostringstream s;
    s << std::setprecision(4) << "loss " << r.total << " (k " << r.heatmap << " v " << r.code << " seg " << r.seg
      << ") " << std::setprecision(3) << r.imagesPerSecond << " img/s";
    return s.str();
  };
  if (options.onStep)
    spec.onStep = [&](const StepReport& s) {
      options.onStep(static_cast<int>(s.done), config.steps, s.latest ? toDetectorRow(*s.latest) : DetectorLogRow{});
    };
  // Seeded per step, so that a resumed run draws the batches the uninterrupted one would have; the
  // frames are the step's first draws, so the next step's can be known (and prefetched) ahead.
  auto stepRng = [&config](int64_t step) {
    return std::mt19937(static_cast<uint32_t>(config.seed) * 7919u + static_cast<uint32_t>(step));
  };
  // The whole batch's picks (the same on every rank), and this rank's shard of them.
  auto drawFrames = [&config, n = frames.size()](std::mt19937& rng) {
    std::uniform_int_distribution<size_t> pick(0, n - 1);
    std::vector<size_t> indices;
    for (int b = 0; b < config.batchSize; ++b) indices.push_back(pick(rng));
    return indices;
  };
  auto shardOf = [shard](const std::vector<size_t>& picks) {
    return std::vector<size_t>(picks.begin() + shard.begin, picks.begin() + shard.end);
  };
  TrainingLoop loop(optimizer, std::move(spec));
  const TrainingLoopResult run = loop.run([&](const StepContext& context) {
    std::mt19937 rng = stepRng(context.step);
    const auto held = frames.frames(shardOf(drawFrames(rng)));
    if (context.step + 1 < config.steps) {
      std::mt19937 next = stepRng(context.step + 1);
      frames.prefetch(shardOf(drawFrames(next)));
    }
    std::vector<const DetectorFrame*> batchFrames;
    std::vector<std::mt19937> generators;
    for (size_t i = 0; i < held.size(); ++i) {
      batchFrames.push_back(held[i].get());
      generators.emplace_back(static_cast<uint32_t>(hashSeeds(static_cast<uint64_t>(config.seed),
                                                              static_cast<uint64_t>(context.step),
                                                              static_cast<uint64_t>(shard.begin) + i)));
    }
    DetectorBatch batch = makeDetectorBatch(batchFrames, config, generators, options.device);
    DetectorOutput out = net->forward(batch.color, batch.depth);
    DetectorLosses l = detectorLosses(out, batch.heatmap, batch.codes, batch.codeWeight, batch.segmentation, config);
    if (options.group) {
      // The normalisers of the whole batch (keypoints, code weight) replace the shard's: the
      // shard's terms become its share of the global ones (as heatmapFocalLoss and codeMapLoss
      // clamp them).
      const double keypoints = (batch.heatmap >= 1.0f - 1e-6f).sum().item<double>();
      const double weight = batch.codeWeight.sum().item<double>();
      std::vector<double> global{keypoints, weight};
      options.group->allReduceSum(global);
      l.heatmap = l.heatmap * (std::max(keypoints, 1.0) / std::max(global[0], 1.0));
      l.code = l.code * (std::max(weight, 1e-6) / std::max(global[1], 1e-6));
      l.seg = l.seg * (static_cast<double>(shard.size()) / config.batchSize);
      l.total = config.weightHeatmap * l.heatmap + config.weightCode * l.code + config.weightSeg * l.seg;
    }
    return StepLoss{options.group ? l.total * lossScaleForShard(options.group.get()) : l.total,
                    {{"heatmap", l.heatmap}, {"code", l.code}, {"segmentation", l.seg}},
                    {l.total.item<double>(), l.heatmap.item<double>(), l.code.item<double>(), l.seg.item<double>()}};
  });
  // The end of the run is checkpointed too, so that a longer run can continue it.
  if (!run.stopped) loop.saveCheckpoint();
  DetectorTrainingReport report;
  report.steps = config.steps;
  report.resumedFrom = static_cast<int>(run.startStep);
  report.interrupted = run.interrupted;
  report.stoppedAt = run.interrupted ? static_cast<int>(run.steps) : 0;
  report.seconds = run.runSeconds;
  for (const auto& r : run.rows) report.log.push_back(toDetectorRow(r));
  net->eval();
  return report;
}

}  // namespace dtf::nets
