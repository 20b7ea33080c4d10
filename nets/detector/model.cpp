#include "nets/detector/model.h"

#include <algorithm>
#include <chrono>
#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/detection/mask_assignment.h"
#include "nets/detector/dataset.h"
#include "nets/detector/peaks.h"
#include "nets/detector/trainer.h"
#include "nets/training/weights_check.h"

namespace dtf::nets {
namespace {
const char* kConfigName = "detector_config.json";
const char* kWeightsName = "detector.pt";
double msSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}
// Batch item 0 of a two-frame output whose item 1 read the mirrored frame: logits averaged with
// item 1 flipped back; codes of item 0 only (see DetectorModel::mirrorAverage).
DetectorOutput averageWithMirror(const DetectorOutput& both) {
  auto mean = [](const torch::Tensor& t) { return ((t[0] + t[1].flip({2})) * 0.5).unsqueeze(0); };
  DetectorOutput out;
  out.heatmapLogits = mean(both.heatmapLogits);
  out.segGlobalLogits = mean(both.segGlobalLogits);
  out.segLocalLogits = mean(both.segLocalLogits);
  out.codes = both.codes.narrow(0, 0, 1);
  return out;
}

}  // namespace

std::vector<Detection> decodeDetections(const DetectorOutput& out, const DetectorConfig& config, cv::Size fullSize,
                                        const cv::Mat& depthMm, double focalPx) {
  torch::NoGradGuard noGrad;
  const double cell = double(fullSize.width) / config.outputWidth();  // full-res pixels per grid cell
  PeakOptions po;
  po.topK = config.topK;
  const bool withWeak = config.weakScoreThreshold > 0 && config.weakScoreThreshold < config.scoreThreshold;
  po.scoreThreshold = withWeak ? config.weakScoreThreshold : config.scoreThreshold;
  po.minDistance = config.minDistancePx / cell;
  const bool metric = std::any_of(config.minDistanceM.begin(), config.minDistanceM.end(), [](double m) { return m > 0; });
  if (metric && focalPx > 0 && depthMm.size() == fullSize && depthMm.type() == CV_16UC1) {
    // The nearest valid reading in the peak's cell (its front surface); no reading: no radius.
    po.radiusOf = [&, cell](const HeatmapPeak& p) {
      const int x0 = static_cast<int>(p.x * cell), y0 = static_cast<int>(p.y * cell);
      const int x1 = std::min(fullSize.width, static_cast<int>((p.x + 1) * cell)),
                y1 = std::min(fullSize.height, static_cast<int>((p.y + 1) * cell));
      uint16_t nearest = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          const uint16_t z = depthMm.at<uint16_t>(y, x);
          if (z > 0 && (nearest == 0 || z < nearest)) nearest = z;
        }
      const double metres = config.minDistanceM[static_cast<size_t>(p.categoryIndex)];
      return nearest ? focalPx * metres / (nearest * 1e-3) / cell : 0.0;
    };
  }
  const torch::Tensor heat = torch::sigmoid(out.heatmapLogits[0]).to(torch::kCPU, torch::kFloat).contiguous();
  auto peaks = extractPeaks(heat, po);
  auto ha = heat.accessor<float, 3>();

  // Foreground at full resolution (bilinear), then one mask per peak.
  auto seg = out.segmentation()[0][0].to(torch::kCPU, torch::kFloat).contiguous();
  cv::Mat segInput(static_cast<int>(seg.size(0)), static_cast<int>(seg.size(1)), CV_32FC1, seg.data_ptr<float>());
  cv::Mat segFull;
  cv::resize(segInput, segFull, fullSize, 0, 0, cv::INTER_LINEAR);
  cv::Mat foreground = segFull > config.maskThreshold;

  const double sx = double(fullSize.width) / config.outputWidth(), sy = double(fullSize.height) / config.outputHeight();
  std::vector<cv::Point2d> centers;
  for (const auto& p : peaks) centers.emplace_back((p.x + 0.5) * sx - 0.5, (p.y + 0.5) * sy - 0.5);
  PeakStrength strength;
  if (withWeak)
    for (const auto& p : peaks) {
      strength.weak.push_back(p.score < config.scoreThreshold);
      strength.category.push_back(p.categoryIndex);
    }
  cv::Mat labels = assignForegroundToPeaks(foreground, centers, 2 * cell, withWeak ? &strength : nullptr);

  auto codes = out.codes[0].to(torch::kCPU, torch::kFloat).contiguous();
  auto ca = codes.accessor<float, 3>();
  std::vector<Detection> dets;
  for (size_t k = 0; k < peaks.size(); ++k) {
    Detection d;
    d.category = kCategories[peaks[k].categoryIndex];
    d.score = peaks[k].score;
    d.centerPx = centers[k];
    for (int64_t c = 0; c < codes.size(0); ++c) d.code.push_back(ca[c][peaks[k].y][peaks[k].x]);
    d.mask = labels == static_cast<int>(k);
    if (withWeak && strength.weak[k] && cv::countNonZero(d.mask) == 0) continue;  // a second maximum on a found object
    for (int64_t c = 0; c < heat.size(0); ++c) {
      float best = 0;
      for (int y = std::max(0, peaks[k].y - 1); y <= std::min<int>(heat.size(1) - 1, peaks[k].y + 1); ++y)
        for (int x = std::max(0, peaks[k].x - 1); x <= std::min<int>(heat.size(2) - 1, peaks[k].x + 1); ++x)
          best = std::max(best, ha[c][y][x]);
      d.categoryScores.push_back(best);
    }
    dets.push_back(std::move(d));
  }
  return dets;
}

DetectorModel::DetectorModel(const DetectorConfig& c, torch::Device d) : config(c), net(DetectorNet(c)), device(d) {
  net->to(device);
  net->eval();
}

DetectorModel DetectorModel::load(const std::filesystem::path& dir, torch::Device device) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir.string(), "not a detector model folder");
  // Another model's folder (pose, field) is named as such rather than by the file it lacks.
  if (!std::filesystem::exists(dir / kConfigName))
    throw InputError(dir.string(), std::string("not a detector model folder (no ") + kConfigName + ")");
  DetectorModel m(readDetectorConfig(dir / kConfigName), device);
  loadDetectorWeights(m.net, dir / kWeightsName, device);
  requireUsableWeights(*m.net, dir / kWeightsName);
  m.net->eval();
  return m;
}

void DetectorModel::save(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  writeDetectorConfig(dir / kConfigName, config);
  saveDetectorWeights(net, dir / kWeightsName);
}

std::vector<Detection> DetectorModel::detect(const RgbdFrame& frame, DetectionTiming* timing) {
  const int minWidth = std::max(1, config.inputWidth / 4), minHeight = std::max(1, config.inputHeight / 4);
  if (frame.colorBgr.cols < minWidth || frame.colorBgr.rows < minHeight)
    throw InputError(frame.prefix + "_color.png",
                     "image is " + std::to_string(frame.colorBgr.cols) + "x" + std::to_string(frame.colorBgr.rows) +
                         "; the detector needs at least " + std::to_string(minWidth) + "x" + std::to_string(minHeight) +
                         " pixels (a quarter of its " + std::to_string(config.inputWidth) + "x" +
                         std::to_string(config.inputHeight) + " input)");
  return detect(frame.colorBgr, frame.depthMm, timing, frame.intrinsics.fx);
}

std::vector<Detection> DetectorModel::detect(const cv::Mat& colorBgr, const cv::Mat& depthMm, DetectionTiming* timing,
                                             double focalPx) {
  if (colorBgr.type() != CV_8UC3 || depthMm.type() != CV_16UC1 || colorBgr.size() != depthMm.size())
    throw std::invalid_argument("detect: colour must be 8-bit BGR and depth 16-bit millimetres of the same size");
  torch::NoGradGuard noGrad;
  auto t0 = std::chrono::steady_clock::now();
  const cv::Size input(config.inputWidth, config.inputHeight);
  cv::Mat color, depth;
  cv::resize(colorBgr, color, input, 0, 0, cv::INTER_AREA);
  cv::resize(depthMm, depth, input, 0, 0, cv::INTER_NEAREST);
  torch::Tensor colorBatch = colorInput(color).unsqueeze(0), depthBatch = depthInput(depth, config).unsqueeze(0);
  if (mirrorAverage) {
    colorBatch = torch::cat({colorBatch, colorBatch.flip({3})});
    depthBatch = torch::cat({depthBatch, depthBatch.flip({3})});
  }
  DetectorOutput out = net->forward(colorBatch.to(device), depthBatch.to(device));
  if (mirrorAverage) out = averageWithMirror(out);
  if (device.is_cuda()) torch::cuda::synchronize();
  if (timing) timing->networkMs = msSince(t0);
  auto t1 = std::chrono::steady_clock::now();
  auto dets = decodeDetections(out, config, colorBgr.size(), depthMm, focalPx);
  if (timing) timing->decodeMs = msSince(t1);
  return dets;
}

}  // namespace dtf::nets
