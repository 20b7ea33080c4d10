#include "nets/classifier/trainer.h"

#include <cmath>
#include <memory>
#include <random>
#include <sstream>

#include "core/common/category.h"
#include "core/common/error.h"
#include "core/common/text_file.h"
#include "core/data/random.h"
#include "core/samples/pose_sample.h"
#include "core/training/learning_rate.h"
#include "core/training/loss_plot.h"
#include "nets/classifier/augmentation.h"
#include "nets/classifier/model_io.h"
#include "nets/pointnet/cloud_input.h"
#include "nets/training/training_loop.h"

namespace dtf::nets {

namespace {
const std::vector<std::string> kColumns = {"loss", "accuracy", "lr", "seconds"};

void writeCurve(const std::filesystem::path& file, const std::vector<TrainingLogRow>& rows) {
  std::vector<LossSeries> series(2);
  series[0].name = "cross-entropy";
  series[1].name = "batch error (1 - accuracy)";
  for (const TrainingLogRow& r : rows) {
    series[0].x.push_back(static_cast<double>(r.step)), series[0].y.push_back(r.cells[0]);
    series[1].x.push_back(static_cast<double>(r.step)), series[1].y.push_back(1 - r.cells[1]);
  }
  writeLossCurvePng(file, series, "point classifier training");
}

// One spoiled cloud of `s`, with a random other sample as the neighbour that bleeds in.
std::vector<Eigen::Vector3f> spoiled(const PoseTrainingSample& s, const std::vector<PoseTrainingSample>& all,
                                     const PointClassifierAugmentation& aug, std::mt19937& rng) {
  std::uniform_int_distribution<size_t> pick(0, all.size() - 1);
  return spoilLikeADetectorMask(s.points, all[pick(rng)].points, aug, rng);
}

// The generator of the batch's cloud `index` at `step`: its draws do not depend on the process
// that prepares it.
std::mt19937 cloudGenerator(uint64_t seed, int64_t step, int64_t index) {
  return std::mt19937(static_cast<uint32_t>(hashSeeds(seed, static_cast<uint64_t>(step), static_cast<uint64_t>(index))));
}

// The training clouds by index, held in memory or read from their frames when fetched.
struct TrainClouds {
  size_t size = 0;
  std::function<Category(size_t)> category;
  std::function<bool(size_t)> hasPoints;
  std::function<std::shared_ptr<const PoseTrainingSample>(size_t)> fetch;
};

PointClassifierTrainingResult trainOn(const PointClassifierConfig& config, const TrainClouds& train,
                                      const std::vector<PoseTrainingSample>& validation,
                                      const std::filesystem::path& outDir, torch::Device device, bool resume,
                                      std::ostream& progress, const nlohmann::json& provenance,
                                      const std::function<void(int64_t)>& onStep,
                                      const std::shared_ptr<DataParallelGroup>& group);
}  // namespace

void writePointClassifierLossCurve(const std::filesystem::path& logCsv, const std::filesystem::path& png) {
  requireRegularFile(logCsv, "training log");
  writeCurve(png, readTrainingLog(logCsv, kColumns.size()));
}

const std::string& pointClassName(int i) {
  return categoryName(i == static_cast<int>(kDistractorClass) ? Category::Distractor : kCategories[static_cast<size_t>(i)]);
}

int ClassifierScore::total() const {
  int n = 0;
  for (const auto& row : confusion)
    for (int v : row) n += v;
  return n;
}

double ClassifierScore::accuracy() const {
  int right = 0;
  for (int c = 0; c < classes; ++c) right += confusion[static_cast<size_t>(c)][static_cast<size_t>(c)];
  return total() > 0 ? static_cast<double>(right) / total() : 0.0;
}

nlohmann::json ClassifierScore::toJson() const {
  nlohmann::json rows;
  for (int t = 0; t < classes; ++t) {
    nlohmann::json row;
    for (int p = 0; p < classes; ++p) row[pointClassName(p)] = confusion[t][p];
    rows[pointClassName(t)] = row;
  }
  return {{"clouds", total()}, {"accuracy", accuracy()}, {"confusion_true_by_predicted", rows}};
}

ClassifierScore scoreClassifier(PointClassifier& net, const std::vector<PoseTrainingSample>& samples, uint32_t seed) {
  ClassifierScore score;
  score.classes = net->config().classes();
  std::mt19937 rng(seed);
  const size_t chunk = 64;
  for (size_t begin = 0; begin < samples.size(); begin += chunk) {
    std::vector<std::vector<Eigen::Vector3f>> clouds;
    const size_t end = std::min(samples.size(), begin + chunk);
    for (size_t i = begin; i < end; ++i) {
      if (pointClassIndex(samples[i].category) >= score.classes) continue;
      auto c = spoiled(samples[i], samples, net->config().augmentation, rng);
      clouds.push_back(c.empty() ? samples[i].points : c);
    }
    auto probabilities = classifyPoints(net, clouds, seed + static_cast<uint32_t>(begin));
    size_t next = 0;
    for (size_t i = begin; i < end; ++i) {
      const int truth = pointClassIndex(samples[i].category);
      if (truth >= score.classes) continue;
      const auto& p = probabilities[next++];
      const int predicted = static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
      score.confusion[static_cast<size_t>(truth)][static_cast<size_t>(predicted)] += 1;
    }
  }
  return score;
}

PointClassifierTrainingResult trainPointClassifier(const PointClassifierConfig& config,
                                                   const std::vector<PoseTrainingSample>& train,
                                                   const std::vector<PoseTrainingSample>& validation,
                                                   const std::filesystem::path& outDir, torch::Device device,
                                                   bool resume, std::ostream& progress, const nlohmann::json& provenance,
                                                   const std::function<void(int64_t)>& onStep,
                                                   std::shared_ptr<DataParallelGroup> group) {
  TrainClouds clouds;
  clouds.size = train.size();
  clouds.category = [&train](size_t i) { return train[i].category; };
  clouds.hasPoints = [&train](size_t i) { return !train[i].points.empty(); };
  clouds.fetch = [&train](size_t i) { return std::shared_ptr<const PoseTrainingSample>(std::shared_ptr<void>(), &train.at(i)); };
  return trainOn(config, clouds, validation, outDir, device, resume, progress, provenance, onStep, group);
}

PointClassifierTrainingResult trainPointClassifier(const PointClassifierConfig& config, const SceneSampleIndex& train,
                                                   const std::vector<PoseTrainingSample>& validation,
                                                   const std::filesystem::path& outDir, torch::Device device,
                                                   bool resume, std::ostream& progress, const nlohmann::json& provenance,
                                                   const std::function<void(int64_t)>& onStep,
                                                   std::shared_ptr<DataParallelGroup> group) {
  TrainClouds clouds;
  clouds.size = train.size();
  clouds.category = [&train](size_t i) { return train.category(i); };
  clouds.hasPoints = [&train](size_t i) { return train.pointCount(i) > 0; };
  clouds.fetch = [&train](size_t i) { return std::make_shared<const PoseTrainingSample>(train.load({i}).front()); };
  return trainOn(config, clouds, validation, outDir, device, resume, progress, provenance, onStep, group);
}

namespace {

PointClassifierTrainingResult trainOn(const PointClassifierConfig& config, const TrainClouds& train,
                                      const std::vector<PoseTrainingSample>& validation,
                                      const std::filesystem::path& outDir, torch::Device device, bool resume,
                                      std::ostream& progress, const nlohmann::json& provenance,
                                      const std::function<void(int64_t)>& onStep,
                                      const std::shared_ptr<DataParallelGroup>& group) {
  const PointClassifierTraining& opt = config.training;
  const int classes = config.classes();
  std::array<std::vector<size_t>, 7> byClass;
  for (size_t i = 0; i < train.size; ++i)
    if (pointClassIndex(train.category(i)) < classes && train.hasPoints(i))
      byClass[static_cast<size_t>(pointClassIndex(train.category(i)))].push_back(i);
  for (int c = 0; c < classes; ++c)
    if (byClass[static_cast<size_t>(c)].empty())
      throw InputError(outDir.string(), "no training cloud of class " + pointClassName(c) + ": a balanced batch needs all " +
                                            std::to_string(classes));
  const int ranks = group ? group->worldSize() : 1;
  if (opt.batch < ranks)
    throw std::invalid_argument("the batch of " + std::to_string(opt.batch) + " is less than the " +
                                std::to_string(ranks) + " processes: every process needs at least one cloud");
  const bool main = !group || group->isMain();
  if (main) std::filesystem::create_directories(outDir);
  torch::manual_seed(opt.seed);
  PointClassifier net(config);
  net->to(device);
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(opt.learningRate));

  TrainingLoopSpec spec =
      cosineScheduleSpec(opt, resume, directoryCheckpoint(*net, optimizer, outDir / "checkpoint", device));
  spec.columns = kColumns;
  spec.logFile = outDir / "log.csv";
  spec.group = group;
  // The window sums the loss, the clouds called right and the clouds seen.
  spec.row = [](const std::vector<double>& sums, int count, double lr, double seconds, double) {
    return std::vector<double>{sums[0] / count, sums[1] / sums[2], lr, seconds};
  };
  spec.progress = &progress;
  spec.label = "classifier";
  spec.progressSuffix = [](const TrainingLogRow& r) {
    std::ostringstream suffix;
    suffix.precision(3);
    suffix << "loss " << r.cells[0] << " accuracy " << r.cells[1];
    return suffix.str();
  };
  if (onStep) spec.onStep = [&onStep](const StepReport& s) { onStep(s.done); };
  TrainingLoop loop(optimizer, std::move(spec));
  net->train();
  const TrainingLoopResult run = loop.run([&](const StepContext& context) {
    std::mt19937 rng = seedStepGenerators(opt.seed, context.step);
    std::uniform_int_distribution<int> pickCategory(0, classes - 1);
    // The whole batch's picks (class, cloud, neighbour), the same on every rank.
    struct Pick {
      int category = 0;
      size_t cloud = 0, neighbour = 0;
    };
    std::vector<Pick> picks(static_cast<size_t>(opt.batch));
    for (Pick& p : picks) {
      p.category = pickCategory(rng);
      const auto& pool = byClass[static_cast<size_t>(p.category)];
      p.cloud = pool[std::uniform_int_distribution<size_t>(0, pool.size() - 1)(rng)];
      p.neighbour = std::uniform_int_distribution<size_t>(0, train.size - 1)(rng);
    }
    const BatchShard shard = group ? shardOfBatch(opt.batch, group->rank(), ranks) : BatchShard{0, opt.batch};
    std::vector<torch::Tensor> clouds;
    std::vector<int64_t> labels;
    for (int64_t b = shard.begin; b < shard.end; ++b) {
      const Pick& p = picks[static_cast<size_t>(b)];
      std::mt19937 own = cloudGenerator(opt.seed, context.step, b);
      const auto s = train.fetch(p.cloud);
      const auto neighbour = train.fetch(p.neighbour);
      auto cloud = spoilLikeADetectorMask(s->points, neighbour->points, config.augmentation, own);
      clouds.push_back(resamplePoints(cloud.empty() ? s->points : cloud, config.points, own));
      labels.push_back(p.category);
    }
    torch::Tensor target = torch::tensor(labels, torch::kLong).to(device);
    torch::Tensor logits = net->forward(torch::cat(clouds).to(device));
    torch::Tensor loss = torch::nn::functional::cross_entropy(logits, target);
    // This rank's share of the batch's mean (all of it in one process).
    const double share = static_cast<double>(shard.size()) / static_cast<double>(opt.batch);
    if (group) loss = loss * share;
    return StepLoss{group ? loss * lossScaleForShard(group.get()) : loss,
                    {{"cross-entropy", loss}},
                    {loss.item<double>(), logits.argmax(1).eq(target).sum().item<double>(),
                     static_cast<double>(shard.size())}};
  });
  const auto& rows = run.rows;
  if (run.stopped) return stoppedTrainingResult<PointClassifierTrainingResult>(run);
  net->eval();
  PointClassifierTrainingResult result;
  result.steps = opt.steps;
  result.seconds = run.seconds;
  if (!rows.empty()) result.firstLoss = rows.front().cells[0], result.lastLoss = rows.back().cells[0];
  if (!main) return result;  // rank 0 writes the model
  if (!validation.empty()) result.validation = scoreClassifier(net, validation, 99);
  nlohmann::json training = provenance.is_object() ? provenance : nlohmann::json::object();
  training["steps"] = opt.steps;
  training["seconds"] = result.seconds;
  training["train_clouds"] = train.size;
  training["threads"] = torch::get_num_threads();
  if (!validation.empty()) training["validation"] = result.validation.toJson();
  savePointClassifier(net, outDir, training);
  loop.saveCheckpoint();
  if (!rows.empty()) writeCurve(outDir / "loss_curve.png", rows);
  return result;
}

}  // namespace

}  // namespace dtf::nets
