#include "core/nets/point_classifier_trainer.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/category.h"
#include "core/common/error.h"
#include "core/common/text_file.h"
#include "core/nets/point_classifier_augmentation.h"
#include "core/nets/point_classifier_io.h"
#include "core/nets/pose_batch.h"
#include "core/nets/training_checkpoint.h"
#include "core/nets/training_divergence.h"
#include "core/nets/training_interrupt.h"
#include "core/nets/training_loss_plot.h"
#include "core/nets/training_progress_bar.h"

namespace dtf::nets {

namespace {
const char* kCsvHeader = "step,loss,accuracy,lr,seconds";

struct LogRow {
  int64_t step = 0;
  double loss = 0, accuracy = 0, lr = 0, seconds = 0;
};

std::vector<LogRow> readLog(const std::filesystem::path& file, int64_t upToStep) {
  std::vector<LogRow> rows;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    LogRow r;
    char c;
    std::istringstream s(line);
    if (s >> r.step >> c >> r.loss >> c >> r.accuracy >> c >> r.lr >> c >> r.seconds && r.step <= upToStep)
      rows.push_back(r);
  }
  return rows;
}

void writeLog(const std::filesystem::path& file, const std::vector<LogRow>& rows) {
  std::ostringstream s;
  s.precision(6);
  s << kCsvHeader << "\n";
  for (const LogRow& r : rows) s << r.step << ',' << r.loss << ',' << r.accuracy << ',' << r.lr << ',' << r.seconds << "\n";
  writeBytesAtomically(file, s.str());
}

void writeCurve(const std::filesystem::path& file, const std::vector<LogRow>& rows) {
  std::vector<LossSeries> series(2);
  series[0].name = "cross-entropy";
  series[1].name = "batch error (1 - accuracy)";
  for (const LogRow& r : rows) {
    series[0].x.push_back(static_cast<double>(r.step)), series[0].y.push_back(r.loss);
    series[1].x.push_back(static_cast<double>(r.step)), series[1].y.push_back(1 - r.accuracy);
  }
  writeLossCurvePng(file, series, "point classifier training");
}

// One spoiled cloud of `s`, with a random other sample as the neighbour that bleeds in.
std::vector<Eigen::Vector3f> spoiled(const PoseTrainingSample& s, const std::vector<PoseTrainingSample>& all,
                                     const PointClassifierAugmentation& aug, std::mt19937& rng) {
  std::uniform_int_distribution<size_t> pick(0, all.size() - 1);
  return spoilLikeADetectorMask(s.points, all[pick(rng)].points, aug, rng);
}
}  // namespace

void writePointClassifierLossCurve(const std::filesystem::path& logCsv, const std::filesystem::path& png) {
  requireRegularFile(logCsv, "training log");
  writeCurve(png, readLog(logCsv, std::numeric_limits<int64_t>::max()));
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
                                                   const std::function<void(int64_t)>& onStep) {
  const PointClassifierTraining& opt = config.training;
  const int classes = config.classes();
  std::array<std::vector<size_t>, 7> byClass;
  for (size_t i = 0; i < train.size(); ++i)
    if (pointClassIndex(train[i].category) < classes && !train[i].points.empty())
      byClass[static_cast<size_t>(pointClassIndex(train[i].category))].push_back(i);
  for (int c = 0; c < classes; ++c)
    if (byClass[static_cast<size_t>(c)].empty())
      throw InputError(outDir.string(), "no training cloud of class " + pointClassName(c) + ": a balanced batch needs all " +
                                            std::to_string(classes));
  std::filesystem::create_directories(outDir);
  torch::manual_seed(opt.seed);
  PointClassifier net(config);
  net->to(device);
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(opt.learningRate));

  const std::filesystem::path ckpt = outDir / "checkpoint";
  int64_t start = 0;
  double secondsBefore = 0;
  std::vector<LogRow> rows;
  // Sums over the log window in progress.
  double windowLoss = 0, windowRight = 0, windowSeen = 0;
  int windowSteps = 0;
  if (resume) {
    if (auto state = loadTrainingCheckpoint(*net, optimizer, ckpt, device)) {
      start = state->step;
      secondsBefore = state->seconds;
      rows = readLog(outDir / "log.csv", start);
      if (state->window.size() == 4) {
        windowLoss = state->window[0], windowRight = state->window[1], windowSeen = state->window[2];
        windowSteps = static_cast<int>(state->window[3]);
      }
      progress << "resuming classifier training at step " << start << " of " << opt.steps << "\n";
    }
  }

  TrainingProgressBar bar("classifier", static_cast<int>(opt.steps), progress);
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return secondsBefore + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  auto checkpoint = [&](int64_t stepsDone) {
    saveTrainingCheckpoint(*net, optimizer, ckpt,
                           {stepsDone, elapsed(), {windowLoss, windowRight, windowSeen, static_cast<double>(windowSteps)}});
  };
  auto stopEarly = [&](int64_t stepsDone, bool interrupted) {
    checkpoint(stepsDone);
    PointClassifierTrainingResult stopped;
    stopped.steps = stepsDone;
    stopped.seconds = elapsed();
    stopped.stopped = true;
    stopped.interrupted = interrupted;
    if (!rows.empty()) stopped.firstLoss = rows.front().loss, stopped.lastLoss = rows.back().loss;
    return stopped;
  };
  net->train();
  for (int64_t step = start; step < opt.steps; ++step) {
    // Every draw of a step comes from generators seeded by its number, so a resumed run
    // continues exactly as the uninterrupted one would have.
    std::mt19937 rng(static_cast<uint32_t>(opt.seed * 7919 + static_cast<uint64_t>(step)));
    torch::manual_seed(opt.seed * 104729 + static_cast<uint64_t>(step));
    const double lr = cosineLearningRate(opt.learningRate, opt.learningRateFinal, opt.steps, step);
    for (auto& group : optimizer.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
    std::uniform_int_distribution<int> pickCategory(0, classes - 1);
    std::vector<torch::Tensor> clouds;
    std::vector<int64_t> labels;
    for (int64_t b = 0; b < opt.batch; ++b) {
      const int c = pickCategory(rng);
      const auto& pool = byClass[static_cast<size_t>(c)];
      const PoseTrainingSample& s = train[pool[std::uniform_int_distribution<size_t>(0, pool.size() - 1)(rng)]];
      auto cloud = spoiled(s, train, config.augmentation, rng);
      clouds.push_back(resamplePoints(cloud.empty() ? s.points : cloud, config.points, rng));
      labels.push_back(c);
    }
    torch::Tensor target = torch::tensor(labels, torch::kLong).to(device);
    torch::Tensor logits = net->forward(torch::cat(clouds).to(device));
    torch::Tensor loss = torch::nn::functional::cross_entropy(logits, target);
    // Read before the optimiser step: a non-finite loss stops the run with the weights of the last
    // finite step.
    const double lossValue = loss.item<double>();
    checkLossFinite("step " + std::to_string(step + 1) + " of " + std::to_string(opt.steps),
                    {{"cross-entropy", lossValue}},
                    divergenceHint(lr, std::filesystem::exists(ckpt / "state.json") ? ckpt.string() : ""));
    optimizer.zero_grad();
    loss.backward();
    optimizer.step();

    windowLoss += lossValue;
    windowRight += logits.argmax(1).eq(target).sum().item<double>();
    windowSeen += static_cast<double>(opt.batch);
    ++windowSteps;
    const bool last = step + 1 == opt.steps;
    if ((step + 1) % opt.logEvery == 0 || last) {
      LogRow r{step + 1, windowLoss / windowSteps, windowRight / windowSeen, lr, elapsed()};
      rows.push_back(r);
      windowLoss = windowRight = windowSeen = 0;
      windowSteps = 0;
      writeLog(outDir / "log.csv", rows);
      std::ostringstream suffix;
      suffix.precision(3);
      suffix << "loss " << r.loss << " accuracy " << r.accuracy;
      bar.update(static_cast<int>(step + 1), suffix.str());
    }
    if ((step + 1) % opt.checkpointEvery == 0 && !last) checkpoint(step + 1);
    if (onStep) onStep(step + 1);
    if (opt.stopAfterStep > 0 && step + 1 == opt.stopAfterStep && !last) return stopEarly(step + 1, false);
    if (trainingInterruptRequested() && !last) return stopEarly(step + 1, true);
  }
  bar.finish();
  net->eval();
  PointClassifierTrainingResult result;
  result.steps = opt.steps;
  result.seconds = elapsed();
  if (!rows.empty()) result.firstLoss = rows.front().loss, result.lastLoss = rows.back().loss;
  if (!validation.empty()) result.validation = scoreClassifier(net, validation, 99);
  nlohmann::json training = provenance.is_object() ? provenance : nlohmann::json::object();
  training["steps"] = opt.steps;
  training["seconds"] = result.seconds;
  training["train_clouds"] = train.size();
  training["threads"] = torch::get_num_threads();
  if (!validation.empty()) training["validation"] = result.validation.toJson();
  savePointClassifier(net, outDir, training);
  saveTrainingCheckpoint(*net, optimizer, ckpt, {opt.steps, result.seconds, {}});
  if (!rows.empty()) writeCurve(outDir / "loss_curve.png", rows);
  return result;
}

}  // namespace dtf::nets
