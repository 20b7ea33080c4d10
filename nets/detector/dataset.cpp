#include "nets/detector/dataset.h"

#include <ATen/CPUGeneratorImpl.h>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/io/nocs_frame_reader.h"

namespace dtf::nets {

const std::vector<float>* FieldCodeTable::find(const std::string& name) const {
  auto it = codes.find(name);
  return it == codes.end() ? nullptr : &it->second;
}

FieldCodeTable readFieldCodeTable(const std::filesystem::path& fieldModelDir) {
  const auto file = fieldModelDir / "manifest.json";
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "cannot open the field model's manifest");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), std::string("not valid JSON: ") + e.what());
  }
  if (!j.contains("instances") || !j["instances"].is_array()) throw InputError(file.string(), "no \"instances\" array");
  FieldCodeTable table;
  int i = 0;
  for (const auto& inst : j["instances"]) {
    const std::string where = file.string() + " instance " + std::to_string(i++);
    if (!inst.contains("name") || !inst["name"].is_string()) throw InputError(where, "no \"name\"");
    if (!inst.contains("v") || !inst["v"].is_array()) throw InputError(where, "no \"v\" code");
    std::vector<float> v;
    for (const auto& x : inst["v"]) {
      if (!x.is_number()) throw InputError(where, "\"v\" must hold numbers");
      v.push_back(x.get<float>());
    }
    if (table.codeSize == 0) table.codeSize = static_cast<int>(v.size());
    if (static_cast<int>(v.size()) != table.codeSize || v.empty()) throw InputError(where, "codes of different sizes");
    table.codes[inst["name"].get<std::string>()] = std::move(v);
  }
  return table;
}

bool objectKeypoint(const cv::Mat& mask, int instanceId, cv::Point2d& keypoint, cv::Rect& box) {
  cv::Mat pixels = mask == instanceId;
  const cv::Moments m = cv::moments(pixels, true);
  if (m.m00 <= 0) return false;
  box = cv::boundingRect(pixels);
  cv::Point2d c(m.m10 / m.m00, m.m01 / m.m00);
  const cv::Point ci(static_cast<int>(std::lround(c.x)), static_cast<int>(std::lround(c.y)));
  if (ci.inside(cv::Rect(0, 0, mask.cols, mask.rows)) && mask.at<uint8_t>(ci) == instanceId) {
    keypoint = c;
    return true;
  }
  double best = std::numeric_limits<double>::infinity();
  for (int y = box.y; y < box.y + box.height; ++y)
    for (int x = box.x; x < box.x + box.width; ++x) {
      if (mask.at<uint8_t>(y, x) != instanceId) continue;
      const double d = (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y);
      if (d < best) best = d, keypoint = cv::Point2d(x, y);
    }
  return true;
}

DetectorFrame makeDetectorFrame(const RgbdFrame& frame, const DetectorConfig& config, const FieldCodeTable* codes) {
  DetectorFrame f;
  f.prefix = frame.prefix;
  f.fullSize = frame.colorBgr.size();
  const cv::Size input(config.inputWidth, config.inputHeight);
  cv::resize(frame.colorBgr, f.colorBgr, input, 0, 0, cv::INTER_AREA);
  cv::resize(frame.depthMm, f.depthMm, input, 0, 0, cv::INTER_NEAREST);
  cv::Mat objects(frame.mask.size(), CV_8UC1, cv::Scalar(0));
  // Output-grid coordinates of a full-resolution pixel centre.
  const double sx = double(config.outputWidth()) / f.fullSize.width;
  const double sy = double(config.outputHeight()) / f.fullSize.height;
  for (const MetaEntry& e : frame.meta) {
    if (e.category == Category::Distractor) continue;
    cv::Point2d keypoint;
    cv::Rect box;
    if (!objectKeypoint(frame.mask, e.instanceId, keypoint, box)) continue;
    objects.setTo(1, frame.mask == e.instanceId);
    DetectorInstance inst;
    inst.categoryIndex = categoryIndex(e.category);
    inst.center = cv::Point2f(static_cast<float>((keypoint.x + 0.5) * sx - 0.5),
                              static_cast<float>((keypoint.y + 0.5) * sy - 0.5));
    inst.boxWidth = static_cast<float>(box.width * sx);
    inst.boxHeight = static_cast<float>(box.height * sy);
    if (codes)
      if (const auto* v = codes->find(e.model)) inst.code = *v;
    f.instances.push_back(std::move(inst));
  }
  cv::resize(objects, f.foreground, input, 0, 0, cv::INTER_NEAREST);
  return f;
}

std::vector<DetectorFrame> loadDetectorFrames(const std::filesystem::path& sceneDir, const DetectorConfig& config,
                                              const FieldCodeTable* codes, int maxFrames) {
  std::vector<DetectorFrame> frames;
  for (const std::string& prefix : listNocsFrames(sceneDir)) {
    if (maxFrames > 0 && static_cast<int>(frames.size()) >= maxFrames) break;
    frames.push_back(makeDetectorFrame(readNocsFrame(prefix), config, codes));
  }
  if (frames.empty()) throw InputError(sceneDir.string(), "no frames (NNNN_color.png) in this folder");
  return frames;
}

torch::Tensor colorInput(const cv::Mat& colorBgr) {
  CV_Assert(colorBgr.type() == CV_8UC3 && colorBgr.isContinuous());
  auto t = torch::from_blob(colorBgr.data, {colorBgr.rows, colorBgr.cols, 3}, torch::kUInt8);
  return (t.permute({2, 0, 1}).to(torch::kFloat) / 255.0 - 0.5) / 0.25;
}

torch::Tensor depthInput(const cv::Mat& depthMm, const DetectorConfig& config) {
  CV_Assert(depthMm.type() == CV_16UC1);
  cv::Mat metres;
  depthMm.convertTo(metres, CV_32F, 1e-3);
  auto d = torch::from_blob(metres.data, {1, metres.rows, metres.cols}, torch::kFloat).clone();
  auto valid = (d > 0).to(torch::kFloat);
  return torch::cat({(d - config.depthMeanM) / config.depthStdM * valid, valid}, 0);
}

namespace {

// The augmentations of DetectorConfig after the jitter, on one normalised colour input [3, H, W].
torch::Tensor augmentColor(torch::Tensor c, const DetectorConfig& config, std::mt19937& rng) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), uniform01(0.0f, 1.0f);
  auto x = c * 0.25 + 0.5;  // back to 0..1
  // BGR luminance weights (Rec. 601).
  auto luminance = [](const torch::Tensor& bgr) { return (0.114 * bgr[0] + 0.587 * bgr[1] + 0.299 * bgr[2]).unsqueeze(0); };
  bool changed = false;
  if (config.contrastJitter > 0) {
    const float k = 1 + static_cast<float>(config.contrastJitter) * unit(rng);
    x = (x - x.mean()) * k + x.mean();
    changed = true;
  }
  if (config.saturationJitter > 0) {
    const float k = 1 + static_cast<float>(config.saturationJitter) * unit(rng);
    auto y = luminance(x);
    x = (x - y) * k + y;
    changed = true;
  }
  if (config.greyProbability > 0 && uniform01(rng) < config.greyProbability) {
    x = luminance(x).expand({3, x.size(1), x.size(2)}).clone();
    changed = true;
  }
  if (config.colorDropoutProbability > 0 && uniform01(rng) < config.colorDropoutProbability) {
    x = torch::full_like(x, 0.5);
    changed = true;
  }
  if (config.colorNoiseSigma > 0) {
    const float sigma = static_cast<float>(config.colorNoiseSigma) * uniform01(rng);
    // The noise from the same generator, so that a run stays deterministic per step.
    auto gen = at::detail::createCPUGenerator(static_cast<std::uint64_t>(rng()));
    x = x + sigma * at::normal(0.0, 1.0, x.sizes(), gen);
    changed = true;
  }
  return changed ? (x.clamp(0, 1) - 0.5) / 0.25 : c;
}

}  // namespace

namespace {
// rngOf(i): the generator frame i's augmentations draw from (null: none).
DetectorBatch detectorBatch(const std::vector<const DetectorFrame*>& frames, const DetectorConfig& config,
                            const std::function<std::mt19937*(size_t)>& rngOf, torch::Device device) {
  std::vector<torch::Tensor> color, depth, heat, codes, weight, seg;
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const float j = static_cast<float>(config.colorJitter);
  for (size_t i = 0; i < frames.size(); ++i) {
    const DetectorFrame* f = frames[i];
    std::mt19937* rng = rngOf(i);
    auto c = colorInput(f->colorBgr);
    if (rng && j > 0) {
      // Gain and offset per channel in [0, 1] units: x' = g x + o, o in [-j/2, j/2].
      auto gain = torch::tensor({1 + j * unit(*rng), 1 + j * unit(*rng), 1 + j * unit(*rng)}).view({3, 1, 1});
      auto offset = torch::tensor({0.5f * j * unit(*rng), 0.5f * j * unit(*rng), 0.5f * j * unit(*rng)}).view({3, 1, 1});
      c = (((c * 0.25 + 0.5) * gain + offset).clamp(0, 1) - 0.5) / 0.25;
    }
    if (rng) c = augmentColor(c, config, *rng);
    color.push_back(c);
    depth.push_back(depthInput(f->depthMm, config));
    auto t = makeDetectorTargets(f->instances, config.outputWidth(), config.outputHeight(), config.codeSize,
                                 config.gaussianMinOverlap);
    heat.push_back(t.heatmap);
    codes.push_back(t.codes);
    weight.push_back(t.codeWeight);
    cv::Mat fg = f->foreground.isContinuous() ? f->foreground : f->foreground.clone();
    seg.push_back(torch::from_blob(fg.data, {1, fg.rows, fg.cols}, torch::kUInt8).to(torch::kFloat));
  }
  DetectorBatch b;
  b.color = torch::stack(color).to(device);
  b.depth = torch::stack(depth).to(device);
  b.heatmap = torch::stack(heat).to(device);
  b.codes = torch::stack(codes).to(device);
  b.codeWeight = torch::stack(weight).to(device);
  b.segmentation = torch::stack(seg).to(device);
  return b;
}
}  // namespace

DetectorBatch makeDetectorBatch(const std::vector<const DetectorFrame*>& frames, const DetectorConfig& config,
                                std::mt19937* rng, torch::Device device) {
  return detectorBatch(frames, config, [rng](size_t) { return rng; }, device);
}

DetectorBatch makeDetectorBatch(const std::vector<const DetectorFrame*>& frames, const DetectorConfig& config,
                                std::vector<std::mt19937>& generators, torch::Device device) {
  if (generators.size() != frames.size())
    throw std::invalid_argument("makeDetectorBatch: " + std::to_string(generators.size()) + " generators for " +
                                std::to_string(frames.size()) + " frames");
  return detectorBatch(frames, config, [&generators](size_t i) { return &generators[i]; }, device);
}

}  // namespace dtf::nets
