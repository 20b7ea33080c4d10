// Frames of a NOCS-layout scene folder turned into what the detector trains and is evaluated on:
// the images resized to the network input, the foreground of the six categories, and each
// object's keypoint, box size and field code on the output grid. Also the network's input tensors.
#pragma once
#include <torch/torch.h>

#include <filesystem>
#include <map>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

#include "core/io/rgbd_frame.h"
#include "nets/detector/config.h"
#include "nets/detector/targets.h"

namespace dtf::nets {

// Per-instance deformation codes v by instance name (the field model's manifest.json).
struct FieldCodeTable {
  int codeSize = 0;
  std::map<std::string, std::vector<float>> codes;
  const std::vector<float>* find(const std::string& name) const;
};

// Reads manifest.json of a field model folder ("instances": [{"name", "v": [...]}, ...]) without
// loading the networks. Throws InputError naming the file.
FieldCodeTable readFieldCodeTable(const std::filesystem::path& fieldModelDir);

// The keypoint of an object: the centroid of its mask pixels, moved to the nearest mask pixel when
// the centroid falls outside the mask (mugs, laptops), so a correct peak always lies on the object.
// mask: CV_8UC1 instance ids. Returns false when the instance has no pixel.
bool objectKeypoint(const cv::Mat& mask, int instanceId, cv::Point2d& keypoint, cv::Rect& box);

struct DetectorFrame {
  std::string prefix;
  cv::Size fullSize;                         // the frame's own size (640x480 for NOCS data)
  cv::Mat colorBgr;                          // CV_8UC3, network input size
  cv::Mat depthMm;                           // CV_16UC1, network input size (nearest neighbour)
  cv::Mat foreground;                        // CV_8UC1 0/1, network input size
  std::vector<DetectorInstance> instances;   // output grid
};

// Objects of the six categories with pixels in the mask; codes from `codes` (may be null) by the
// meta.txt model name.
DetectorFrame makeDetectorFrame(const RgbdFrame& frame, const DetectorConfig& config, const FieldCodeTable* codes);

// Every frame of `sceneDir` (maxFrames > 0: the first ones only). Throws InputError on a bad frame.
std::vector<DetectorFrame> loadDetectorFrames(const std::filesystem::path& sceneDir, const DetectorConfig& config,
                                              const FieldCodeTable* codes, int maxFrames = 0);

// Network inputs from images already at the input size: colour [3, H, W] (BGR / 255 - 0.5) / 0.25;
// depth [2, H, W]: (metres - depthMeanM) / depthStdM where valid (else 0), and validity 0/1.
torch::Tensor colorInput(const cv::Mat& colorBgr);
torch::Tensor depthInput(const cv::Mat& depthMm, const DetectorConfig& config);

struct DetectorBatch {
  torch::Tensor color, depth;             // [B, 3, H, W], [B, 2, H, W]
  torch::Tensor heatmap, codes, codeWeight;  // [B, 6, h, w], [B, D, h, w], [B, 1, h, w]
  torch::Tensor segmentation;             // [B, 1, H, W]
};

// rng: colour jitter (per-channel gain and offset of amplitude config.colorJitter) and the other
// colour augmentations of the config; null = none.
DetectorBatch makeDetectorBatch(const std::vector<const DetectorFrame*>& frames, const DetectorConfig& config,
                                std::mt19937* rng, torch::Device device);
// The same with frame i's augmentations drawn from generators[i] (one per frame), so that a
// frame's draws depend neither on the other frames of the batch nor on the process preparing it.
DetectorBatch makeDetectorBatch(const std::vector<const DetectorFrame*>& frames, const DetectorConfig& config,
                                std::vector<std::mt19937>& generators, torch::Device device);

}  // namespace dtf::nets
