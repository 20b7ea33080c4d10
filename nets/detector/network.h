// The RGB-D detector network (paper Section 3.1, "multi-modal representation extraction"), sized
// for a 2-core CPU: two small convolutional streams (RGB and depth), `encoderStages` (3 or 4)
// stride-2 stages of two 3x3 conv+BN+ReLU each (widths w, 2w, 4w[, 8w]), a W-AdaIN block after
// every stage that re-styles the RGB features with statistics predicted from the depth features,
// the two streams concatenated, a top-down path back to output stride 4 (a 4th stage's stride-16
// map is upsampled and merged into stride 8 by a 1x1 conv; then the stride-8 map is upsampled and
// merged with stride 4; the first conv of that merge is 3x3 or, with decoderFusionKernel 1, 1x1),
// and three heads (their hidden 3x3 layers full or, with separableHeads, depthwise + pointwise):
//   heatmap   Y: one channel per category (logits; sigmoid gives CenterNet scores),
//   codes     V: the deformation-feature map, codeSize channels,
//   masks     S = sigmoid(S_g) * sigmoid(S_l): S_g from the heatmap branch, S_l from the code
//             branch, each a 1-channel logit map bilinearly upsampled to the input size.
#pragma once
#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "nets/detector/config.h"

namespace dtf::nets {

// Counts multiply-accumulates of every convolution and linear layer run while one is alive on
// this thread (FLOPs = 2 x MACs). Used to state the network's cost from a real forward pass.
class MacCounter {
 public:
  MacCounter();
  ~MacCounter();
  int64_t macs() const { return macs_; }
  static void add(int64_t n);

 private:
  int64_t macs_ = 0;
  MacCounter* previous_ = nullptr;
};

// Conv2d that reports its MACs to an active MacCounter (groups = in: a depthwise convolution).
class CountedConvImpl : public torch::nn::Module {
 public:
  CountedConvImpl(int in, int out, int kernel, int stride, bool bias, int groups = 1);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Conv2d conv{nullptr};

 private:
  int64_t macsPerOutputPixel_;
};
TORCH_MODULE(CountedConv);

// kxk conv (stride 1 or 2; 3x3 unless told) + batch norm + ReLU.
class ConvBnReluImpl : public torch::nn::Module {
 public:
  ConvBnReluImpl(int in, int out, int stride, int kernel = 3);
  torch::Tensor forward(const torch::Tensor& x);

 private:
  CountedConv conv_{nullptr};
  torch::nn::BatchNorm2d bn_{nullptr};
};
TORCH_MODULE(ConvBnRelu);

// W-AdaIN (weighted adaptive instance normalisation) as implemented here: the RGB features are
// normalised per sample and channel (instance statistics mu_r, sigma_r); the depth features'
// statistics (mu_d, log sigma_d) go through a learned affine map (initialised to the identity) to
// give a target mean and log-std; the result blends with the input by a learned per-channel weight
//   out = (1 - a) * F_r + a * (sigma * (F_r - mu_r) / sigma_r + mu),   a = sigmoid(alpha), alpha_0 = 0.
class WAdaInImpl : public torch::nn::Module {
 public:
  explicit WAdaInImpl(int channels);
  torch::Tensor forward(const torch::Tensor& rgb, const torch::Tensor& depth);

 private:
  int channels_;
  torch::nn::Linear statsMap_{nullptr};
  torch::Tensor alpha_;
};
TORCH_MODULE(WAdaIn);

struct DetectorOutput {
  torch::Tensor heatmapLogits;    // [B, 6, H/4, W/4]
  torch::Tensor codes;            // [B, codeSize, H/4, W/4]
  torch::Tensor segGlobalLogits;  // [B, 1, H, W]  S_g (before the sigmoid), from the heatmap branch
  torch::Tensor segLocalLogits;   // [B, 1, H, W]  S_l (before the sigmoid), from the code branch
  // S = sigmoid(S_g) * sigmoid(S_l), [B, 1, H, W].
  torch::Tensor segmentation() const;
};

class DetectorNetImpl : public torch::nn::Module {
 public:
  explicit DetectorNetImpl(const DetectorConfig& config);
  // color: [B, 3, H, W] normalised RGB; depth: [B, 2, H, W] (normalised depth, validity 0/1).
  DetectorOutput forward(const torch::Tensor& color, const torch::Tensor& depth);
  int codeSize() const { return codeSize_; }

 private:
  int codeSize_;
  std::vector<ConvBnRelu> rgb_, depth_;  // two per stage: [2 * stage + k]
  std::vector<WAdaIn> fusion_;
  int stages_;
  // Stride-16 -> stride-8 merge, present with a 4th stage only (a 1x1 conv: at 40x30 cells a 3x3
  // over 24w channels would cost more than the whole 4th stage).
  ConvBnRelu lateral3_{nullptr};
  ConvBnRelu up1_{nullptr}, up2_{nullptr};
  CountedConv heatHidden_{nullptr}, heatOut_{nullptr}, segGlobal_{nullptr};
  CountedConv codeHidden_{nullptr}, codeOut_{nullptr}, segLocal_{nullptr};
  // With separableHeads: the depthwise 3x3 before each hidden layer, which is then a 1x1.
  CountedConv heatDepthwise_{nullptr}, codeDepthwise_{nullptr};
};
TORCH_MODULE(DetectorNet);

// Number of trainable parameters.
int64_t countParameters(torch::nn::Module& module);
// FLOPs (2 x MACs of the convolutions and linear layers) of one forward pass on one frame at the
// configured input size, measured by running it.
int64_t measureDetectorFlops(DetectorNet& net, const DetectorConfig& config);

}  // namespace dtf::nets
