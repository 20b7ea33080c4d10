// Hyper-parameters of the RGB-D detector (network size, input resolution, loss weights, training
// schedule, peak extraction), read from a JSON file so that every shipped model carries the
// settings that produced it (training input: assets/detector/train_config.json; a model folder
// keeps its resolved copy, detector_config.json, beside the weights).
#pragma once
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace dtf::nets {

struct DetectorConfig {
  // Network. The frame is resized to inputWidth x inputHeight (640x480 -> 320x240 by default);
  // the heads run at output stride 4 of that input.
  int inputWidth = 320;
  int inputHeight = 240;
  int baseWidth = 16;  // encoder widths w, 2w, 4w (, 8w) per stream
  // Channels of the stride-4 decoder and of both heads' hidden layers. 0 (the default, and
  // every config written before this option) reads as 4 x baseWidth, the width of detectors
  // v1-v5. The stride-4 convolutions are most of the detector's cost: 32 instead of 64 cuts
  // its multiply-adds by more than half.
  int decoderWidth = 0;
  // Kernel of the first stride-4 convolution (up1), which merges the upsampled stride-8 map
  // (8w channels) with the stride-4 map (4w): 3 (detectors v1-v5) or 1. With 12w input channels
  // its 3x3 version is the detector's single most expensive layer; the 3x3 after it (up2) keeps
  // the spatial context.
  int decoderFusionKernel = 3;
  // The two heads' hidden 3x3 convolutions as a depthwise 3x3 followed by a pointwise 1x1 (a
  // factorised 3x3, about 1/7 of the multiply-adds at 64 channels) instead of a full 3x3.
  bool separableHeads = false;
  // Stride-2 encoder stages per stream: 3 (detectors v1-v4) or 4 (a stride-16 stage whose
  // receptive field covers a whole object at 320x240; its map is merged back into stride 8).
  int encoderStages = 3;
  int codeSize = 64;   // channels of the deformation-feature map V (= the field's code size)
  double depthMeanM = 0.8, depthStdM = 0.4;  // depth normalisation (metres)

  // Loss weights: the paper's {v, seg, k} = {5, 1, 1}.
  double weightCode = 5.0, weightSeg = 1.0, weightHeatmap = 1.0;
  double gaussianMinOverlap = 0.7;  // CenterNet's radius rule

  // Training.
  int steps = 2000;
  int batchSize = 8;
  double learningRate = 2e-3;
  double learningRateFinalFactor = 0.1;  // cosine decay to this fraction of learningRate
  double colorJitter = 0.15;             // per-channel gain and offset amplitude
  // Colour augmentations beyond the jitter, so that the detector does not lean on colour where real
  // photographs differ from the generator (each 0 = off, and then draws nothing: an older config
  // trains exactly as before). Per training image, in this order: contrast and saturation scaled by
  // 1 + U(-a, a); with probability greyProbability the luminance in all three channels; with
  // colorDropoutProbability the colour replaced by mid-grey, which leaves depth alone to decide;
  // Gaussian pixel noise of sigma U(0, colorNoiseSigma) (0..1 units).
  double contrastJitter = 0.0, saturationJitter = 0.0;
  double greyProbability = 0.0, colorDropoutProbability = 0.0;
  double colorNoiseSigma = 0.0;
  int seed = 1;
  int logEvery = 20;
  int checkpointEvery = 200;

  // Peak extraction and masks.
  int topK = 64;
  double scoreThreshold = 0.3;
  // Peaks from this score up to scoreThreshold (0: none) are weak: kept, except where one lies
  // on the foreground of a strong peak of its own category (core/detection/mask_assignment.h), where
  // it is most likely a second maximum on that object and would take part of its mask.
  double weakScoreThreshold = 0;
  double minDistancePx = 10.0;  // in full-resolution pixels; 0 turns the suppression off
  // The same in metres at the stronger peak's depth, per category of that peak (bottle .. mug;
  // 0: off; the larger of the two distances applies): a laptop's duplicate peaks lie farther
  // apart than a can's. Needs the camera's focal length (detect() on an RgbdFrame has it).
  std::array<double, 6> minDistanceM{};
  double maskThreshold = 0.5;

  int resolvedDecoderWidth() const { return decoderWidth > 0 ? decoderWidth : 4 * baseWidth; }
  int outputStride() const { return 4; }
  int outputWidth() const { return inputWidth / outputStride(); }
  int outputHeight() const { return inputHeight / outputStride(); }
};

// Throws InputError naming `where` and the field on a wrong type or an out-of-range value.
// Fields that are absent keep their defaults; unknown fields are an error (typos must not pass).
DetectorConfig detectorConfigFromJson(const nlohmann::json& j, const std::string& where);
nlohmann::json detectorConfigToJson(const DetectorConfig& c);
DetectorConfig readDetectorConfig(const std::filesystem::path& file);
void writeDetectorConfig(const std::filesystem::path& file, const DetectorConfig& c);

}  // namespace dtf::nets
