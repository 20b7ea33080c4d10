// A trained detector ready to run on frames: its config, its network, and the decoding of the
// network's output into objects (peaks -> category, score, centre pixel, code v, instance mask).
// A model folder holds detector_config.json (with the code size of the field it was trained
// against) and detector.pt (the weights).
#pragma once
#include <torch/torch.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <vector>

#include "core/common/category.h"
#include "core/io/rgbd_frame.h"
#include "nets/detector/config.h"
#include "nets/detector/network.h"

namespace dtf::nets {

struct Detection {
  Category category = Category::Bottle;
  float score = 0;
  cv::Point2d centerPx;     // the peak, in the frame's full-resolution pixels
  std::vector<float> code;  // V at the peak (the object's deformation code v)
  // Every category's heatmap probability at the peak (kCategories order; the highest in the
  // peak's 3x3 neighbourhood): what the category check (nets/pipeline/category_check.h) may try.
  // Empty for detections that do not come from the heatmap (ground-truth masks).
  std::vector<float> categoryScores;
  cv::Mat mask;             // CV_8UC1 0/255 at the frame's full resolution (may be all zero)
};

struct DetectionTiming {
  double networkMs = 0, decodeMs = 0;  // the forward pass; peaks and masks
};

// The peaks of one frame's output (batch item 0) as detections with masks at fullSize; the
// mask rule is assignForegroundToPeaks (core/detection/mask_assignment.h) with a gap of two grid cells.
// depthMm (full size) and focalPx, when given, turn on config.minDistanceM.
std::vector<Detection> decodeDetections(const DetectorOutput& out, const DetectorConfig& config, cv::Size fullSize,
                                        const cv::Mat& depthMm = {}, double focalPx = 0);

class DetectorModel {
 public:
  DetectorModel(const DetectorConfig& config, torch::Device device);  // untrained weights
  // Throws InputError naming the file when the folder lacks a config or weights that fit it.
  static DetectorModel load(const std::filesystem::path& dir, torch::Device device);
  // Writes detector_config.json and detector.pt atomically into dir (created if needed).
  void save(const std::filesystem::path& dir);

  // colorBgr CV_8UC3 and depthMm CV_16UC1 of the same size, any size (resized to the input).
  // focalPx: the camera's focal length in pixels of colorBgr (0: unknown, minDistanceM off).
  std::vector<Detection> detect(const cv::Mat& colorBgr, const cv::Mat& depthMm, DetectionTiming* timing = nullptr,
                                double focalPx = 0);
  // The same on a frame read from disk, after checking that it is not far smaller than the
  // network's input (below a quarter of it a few pixels would be upsampled into confident
  // nonsense): throws InputError naming the colour file then.
  std::vector<Detection> detect(const RgbdFrame& frame, DetectionTiming* timing = nullptr);

  DetectorConfig config;
  // Test-time mirror averaging: the network also reads the frame mirrored left to right, and the
  // heatmap and mask logits are the means of the two passes (the mirrored pass flipped back), so
  // an object one view barely shows can still make a peak. Codes come from the unmirrored pass
  // alone: a mirrored camera or laptop is another shape. Costs a second network pass.
  bool mirrorAverage = false;
  DetectorNet net{nullptr};
  torch::Device device;
};

}  // namespace dtf::nets
