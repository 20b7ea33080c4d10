#include "core/nets/detector_trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/nets/detector_losses.h"
#include "core/nets/training_loss_plot.h"
#include "core/nets/training_divergence.h"
#include "core/nets/training_interrupt.h"

namespace dtf::nets {
namespace {

const char* kCheckpointName = "detector_checkpoint.pt";
const char* kLogName = "training_log.csv";

double learningRateAt(const DetectorConfig& c, int step) {
  const double t = c.steps > 1 ? double(step) / (c.steps - 1) : 1.0;
  const double f = c.learningRateFinalFactor + (1 - c.learningRateFinalFactor) * 0.5 * (1 + std::cos(M_PI * t));
  return c.learningRate * f;
}

// The loss log's window in progress (sums of the steps since its last row and their count), kept in
// the checkpoint so that a run interrupted between two rows logs the row as the uninterrupted one.
torch::Tensor windowTensor(const DetectorLogRow& sums, int count) {
  return torch::tensor(std::vector<double>{sums.total, sums.heatmap, sums.code, sums.seg, double(count)}, torch::kDouble);
}

void saveCheckpoint(DetectorNet& net, torch::optim::Adam& optimizer, int step, const DetectorLogRow& windowSums,
                    int windowCount, const std::filesystem::path& file) {
  torch::serialize::OutputArchive archive, netArchive, optArchive;
  net->save(netArchive);
  optimizer.save(optArchive);
  archive.write("net", netArchive);
  archive.write("optimizer", optArchive);
  archive.write("step", torch::tensor(static_cast<int64_t>(step)));
  archive.write("window", windowTensor(windowSums, windowCount));
  writeFileAtomically(file, [&](const std::filesystem::path& tmp) { archive.save_to(tmp.string()); });
}

int loadCheckpoint(DetectorNet& net, torch::optim::Adam& optimizer, const std::filesystem::path& file,
                   torch::Device device, DetectorLogRow& windowSums, int& windowCount) {
  try {
    torch::serialize::InputArchive archive, netArchive, optArchive;
    archive.load_from(file.string(), device);
    archive.read("net", netArchive);
    net->load(netArchive);
    archive.read("optimizer", optArchive);
    optimizer.load(optArchive);
    torch::Tensor step;
    archive.read("step", step);
    torch::Tensor window;
    if (archive.try_read("window", window) && window.numel() == 5) {  // absent in older checkpoints
      window = window.to(torch::kCPU, torch::kDouble);
      windowSums.total = window[0].item<double>();
      windowSums.heatmap = window[1].item<double>();
      windowSums.code = window[2].item<double>();
      windowSums.seg = window[3].item<double>();
      windowCount = static_cast<int>(window[4].item<double>());
    }
    return static_cast<int>(step.item<int64_t>());
  } catch (const c10::Error& e) {
    throw InputError(file.string(), std::string("not a detector checkpoint of this configuration: ") + e.what_without_backtrace());
  }
}

}  // namespace

void writeDetectorLog(const std::filesystem::path& file, const std::vector<DetectorLogRow>& rows) {
  std::ostringstream s;
  s.precision(8);
  s << "step,total,heatmap,code,seg,learning_rate,images_per_second\n";
  for (const auto& r : rows)
    s << r.step << "," << r.total << "," << r.heatmap << "," << r.code << "," << r.seg << "," << r.learningRate << ","
      << r.imagesPerSecond << "\n";
  writeBytesAtomically(file, s.str());
}

std::vector<DetectorLogRow> readDetectorLog(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "cannot open the training log");
  std::vector<DetectorLogRow> rows;
  std::string line;
  std::getline(in, line);  // header
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty()) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ls(line);
    DetectorLogRow r;
    if (!(ls >> r.step >> r.total >> r.heatmap >> r.code >> r.seg >> r.learningRate >> r.imagesPerSecond))
      throw InputError(file.string() + ":" + std::to_string(lineNo), "expected 7 comma-separated numbers");
    rows.push_back(r);
  }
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
  if (frames.empty()) throw std::invalid_argument("trainDetector: no frames");
  net->to(options.device);
  net->train();
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(config.learningRate));
  DetectorTrainingReport report;
  const bool checkpoints = !options.checkpointDir.empty();
  const auto checkpointFile = options.checkpointDir / kCheckpointName;
  const auto logFile = options.checkpointDir / kLogName;
  int start = 0;
  DetectorLogRow acc;  // sums over the log window in progress
  int inInterval = 0;
  if (checkpoints && options.resume && std::filesystem::exists(checkpointFile)) {
    start = loadCheckpoint(net, optimizer, checkpointFile, options.device, acc, inInterval);
    if (std::filesystem::exists(logFile))
      for (const auto& r : readDetectorLog(logFile))
        if (r.step <= start) report.log.push_back(r);
    report.resumedFrom = start;
  }
  if (checkpoints) std::filesystem::create_directories(options.checkpointDir);

  const auto t0 = std::chrono::steady_clock::now();
  auto intervalStart = t0;
  DetectorLogRow latest = report.log.empty() ? DetectorLogRow{} : report.log.back();
  for (int step = start; step < config.steps; ++step) {
    // Seeded per step, so that a resumed run draws the batches the uninterrupted one would have.
    std::mt19937 rng(static_cast<uint32_t>(config.seed) * 7919u + static_cast<uint32_t>(step));
    std::uniform_int_distribution<size_t> pick(0, frames.size() - 1);
    std::vector<const DetectorFrame*> batchFrames;
    for (int b = 0; b < config.batchSize; ++b) batchFrames.push_back(&frames[pick(rng)]);
    DetectorBatch batch = makeDetectorBatch(batchFrames, config, &rng, options.device);

    const double lr = learningRateAt(config, step);
    for (auto& group : optimizer.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
    optimizer.zero_grad();
    DetectorOutput out = net->forward(batch.color, batch.depth);
    DetectorLosses l = detectorLosses(out, batch.heatmap, batch.codes, batch.codeWeight, batch.segmentation, config);
    // Read before the optimiser step: a non-finite loss stops the run with the weights of the last
    // finite step.
    const double total = l.total.item<double>(), heatmap = l.heatmap.item<double>(), code = l.code.item<double>(),
                 seg = l.seg.item<double>();
    if (!std::isfinite(total))
      checkLossFinite("step " + std::to_string(step + 1) + " of " + std::to_string(config.steps),
                      {{"heatmap", heatmap}, {"code", code}, {"segmentation", seg}, {"total", total}},
                      divergenceHint(lr, checkpoints && std::filesystem::exists(checkpointFile) ? checkpointFile.string() : ""));
    l.total.backward();
    optimizer.step();

    acc.total += total;
    acc.heatmap += heatmap;
    acc.code += code;
    acc.seg += seg;
    ++inInterval;
    const int done = step + 1;
    if (done % config.logEvery == 0 || done == config.steps) {
      const auto now = std::chrono::steady_clock::now();
      const double s = std::chrono::duration<double>(now - intervalStart).count();
      DetectorLogRow r;
      r.step = done;
      r.total = acc.total / inInterval;
      r.heatmap = acc.heatmap / inInterval;
      r.code = acc.code / inInterval;
      r.seg = acc.seg / inInterval;
      r.learningRate = lr;
      r.imagesPerSecond = s > 0 ? inInterval * config.batchSize / s : 0;
      report.log.push_back(r);
      latest = r;
      acc = DetectorLogRow{};
      inInterval = 0;
      intervalStart = now;
    }
    const bool checkpointed = checkpoints && (done % config.checkpointEvery == 0 || done == config.steps);
    if (checkpointed) {
      saveCheckpoint(net, optimizer, done, acc, inInterval, checkpointFile);
      writeDetectorLog(logFile, report.log);
    }
    if (options.onStep) options.onStep(done, config.steps, latest);
    if (options.stopAfterStep > 0 && done >= options.stopAfterStep) break;
    if (trainingInterruptRequested() && done < config.steps) {
      if (checkpoints && !checkpointed) {
        saveCheckpoint(net, optimizer, done, acc, inInterval, checkpointFile);
        writeDetectorLog(logFile, report.log);
      }
      report.interrupted = true;
      report.stoppedAt = done;
      break;
    }
  }
  report.steps = config.steps;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  net->eval();
  return report;
}

}  // namespace dtf::nets
