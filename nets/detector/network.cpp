#include "nets/detector/network.h"

#include "core/common/category.h"

namespace dtf::nets {
namespace {
thread_local MacCounter* activeCounter = nullptr;
namespace F = torch::nn::functional;

// Per-sample, per-channel variance over H x W (biased) of x given its mean [B, C, 1, 1]. The same
// value as x.var({2, 3}, false), computed as the mean squared deviation: libtorch 1.13's var over
// spatial dimensions is about 4x slower on the CPU, and the 16 calls of a forward pass cost 9 ms.
torch::Tensor spatialVariance(const torch::Tensor& x, const torch::Tensor& mean) {
  return (x - mean).square().mean({2, 3}, true);
}
}  // namespace

MacCounter::MacCounter() : previous_(activeCounter) { activeCounter = this; }
MacCounter::~MacCounter() { activeCounter = previous_; }
void MacCounter::add(int64_t n) {
  if (activeCounter) activeCounter->macs_ += n;
}

CountedConvImpl::CountedConvImpl(int in, int out, int kernel, int stride, bool bias, int groups)
    : macsPerOutputPixel_(int64_t(in / groups) * out * kernel * kernel) {
  conv = register_module("conv", torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, kernel)
                                                       .stride(stride)
                                                       .padding(kernel / 2)
                                                       .groups(groups)
                                                       .bias(bias)));
}

torch::Tensor CountedConvImpl::forward(const torch::Tensor& x) {
  torch::Tensor y = conv->forward(x);
  MacCounter::add(macsPerOutputPixel_ * y.size(0) * y.size(2) * y.size(3));
  return y;
}

ConvBnReluImpl::ConvBnReluImpl(int in, int out, int stride, int kernel) {
  conv_ = register_module("conv", CountedConv(in, out, kernel, stride, false));
  bn_ = register_module("bn", torch::nn::BatchNorm2d(out));
}

torch::Tensor ConvBnReluImpl::forward(const torch::Tensor& x) { return torch::relu(bn_->forward(conv_->forward(x))); }

WAdaInImpl::WAdaInImpl(int channels) : channels_(channels) {
  statsMap_ = register_module("statsMap", torch::nn::Linear(2 * channels, 2 * channels));
  torch::NoGradGuard noGrad;
  statsMap_->weight.copy_(torch::eye(2 * channels));
  statsMap_->bias.zero_();
  alpha_ = register_parameter("alpha", torch::zeros({channels}));
}

torch::Tensor WAdaInImpl::forward(const torch::Tensor& rgb, const torch::Tensor& depth) {
  const double eps = 1e-5;
  auto muR = rgb.mean({2, 3}, true);
  auto sigmaR = (spatialVariance(rgb, muR) + eps).sqrt();
  auto muD = depth.mean({2, 3}, true);
  auto logSigmaD = 0.5 * (spatialVariance(depth, muD) + eps).log();
  auto target = statsMap_->forward(torch::cat({muD.flatten(1), logSigmaD.flatten(1)}, 1));  // [B, 2C]
  MacCounter::add(int64_t(rgb.size(0)) * 4 * channels_ * channels_);
  auto mu = target.slice(1, 0, channels_).unsqueeze(-1).unsqueeze(-1);
  auto sigma = target.slice(1, channels_, 2 * channels_).exp().unsqueeze(-1).unsqueeze(-1);
  auto stylised = sigma * (rgb - muR) / sigmaR + mu;
  auto a = torch::sigmoid(alpha_).view({1, channels_, 1, 1});
  return (1 - a) * rgb + a * stylised;
}

torch::Tensor DetectorOutput::segmentation() const {
  return torch::sigmoid(segGlobalLogits) * torch::sigmoid(segLocalLogits);
}

DetectorNetImpl::DetectorNetImpl(const DetectorConfig& config)
    : codeSize_(config.codeSize), stages_(config.encoderStages) {
  const int w = config.baseWidth;
  const int widths[4] = {w, 2 * w, 4 * w, 8 * w};
  int inRgb = 3, inDepth = 2;
  // Module names stay those of the 3-stage network so that its weights load unchanged.
  for (int s = 0; s < stages_; ++s) {
    const std::string n = std::to_string(s);
    rgb_.push_back(register_module("rgb" + n + "a", ConvBnRelu(inRgb, widths[s], 2)));
    rgb_.push_back(register_module("rgb" + n + "b", ConvBnRelu(widths[s], widths[s], 1)));
    depth_.push_back(register_module("depth" + n + "a", ConvBnRelu(inDepth, widths[s], 2)));
    depth_.push_back(register_module("depth" + n + "b", ConvBnRelu(widths[s], widths[s], 1)));
    fusion_.push_back(register_module("fusion" + n, WAdaIn(widths[s])));
    inRgb = inDepth = widths[s];
  }
  // A 4th stage's fused map (16w channels) x2, concatenated with the stride-8 fused map (8w),
  // merged back to 8w channels.
  if (stages_ == 4) lateral3_ = register_module("lateral3", ConvBnRelu(16 * w + 8 * w, 8 * w, 1, 1));
  // Upsampling stage: the stride-8 map (8w channels) x2, concatenated with the stride-4 fused map
  // (4w channels); the decoder and the heads' hidden layers are D wide.
  const int D = config.resolvedDecoderWidth();
  up1_ = register_module("up1", ConvBnRelu(8 * w + 4 * w, D, 1, config.decoderFusionKernel));
  up2_ = register_module("up2", ConvBnRelu(D, D, 1));
  // A separable hidden layer: depthwise 3x3 (no bias: the pointwise one's absorbs it), then 1x1.
  const int hiddenKernel = config.separableHeads ? 1 : 3;
  if (config.separableHeads) {
    heatDepthwise_ = register_module("heatDepthwise", CountedConv(D, D, 3, 1, false, D));
    codeDepthwise_ = register_module("codeDepthwise", CountedConv(D, D, 3, 1, false, D));
  }
  heatHidden_ = register_module("heatHidden", CountedConv(D, D, hiddenKernel, 1, true));
  heatOut_ = register_module("heatOut", CountedConv(D, kNumCategories, 1, 1, true));
  segGlobal_ = register_module("segGlobal", CountedConv(D, 1, 1, 1, true));
  codeHidden_ = register_module("codeHidden", CountedConv(D, D, hiddenKernel, 1, true));
  codeOut_ = register_module("codeOut", CountedConv(D, config.codeSize, 1, 1, true));
  segLocal_ = register_module("segLocal", CountedConv(D, 1, 1, 1, true));
  // CenterNet's prior: start every heatmap score near 0.1 so the focal loss is not swamped.
  torch::NoGradGuard noGrad;
  heatOut_->conv->bias.fill_(-2.19);
}

DetectorOutput DetectorNetImpl::forward(const torch::Tensor& color, const torch::Tensor& depth) {
  torch::Tensor r = color, d = depth, fusedStride4, fusedStride8;
  for (int s = 0; s < stages_; ++s) {
    r = rgb_[2 * s + 1]->forward(rgb_[2 * s]->forward(r));
    d = depth_[2 * s + 1]->forward(depth_[2 * s]->forward(d));
    r = fusion_[s]->forward(r, d);
    if (s == 1) fusedStride4 = torch::cat({r, d}, 1);
    if (s == 2) fusedStride8 = torch::cat({r, d}, 1);
  }
  auto resizeTo = [](const torch::Tensor& x, const torch::Tensor& like) {
    return F::interpolate(x, F::InterpolateFuncOptions()
                                 .size(std::vector<int64_t>{like.size(2), like.size(3)})
                                 .mode(torch::kBilinear)
                                 .align_corners(false));
  };
  if (stages_ == 4)
    fusedStride8 = lateral3_->forward(torch::cat({resizeTo(torch::cat({r, d}, 1), fusedStride8), fusedStride8}, 1));
  auto features = up2_->forward(up1_->forward(torch::cat({resizeTo(fusedStride8, fusedStride4), fusedStride4}, 1)));

  const auto inputSize = std::vector<int64_t>{color.size(2), color.size(3)};
  auto upsample = [&](const torch::Tensor& x) {
    return F::interpolate(x, F::InterpolateFuncOptions().size(inputSize).mode(torch::kBilinear).align_corners(false));
  };
  DetectorOutput out;
  auto hidden = [&](CountedConv& depthwise, CountedConv& conv) {
    return torch::relu(conv->forward(depthwise ? depthwise->forward(features) : features));
  };
  auto heat = hidden(heatDepthwise_, heatHidden_);
  out.heatmapLogits = heatOut_->forward(heat);
  out.segGlobalLogits = upsample(segGlobal_->forward(heat));
  auto code = hidden(codeDepthwise_, codeHidden_);
  out.codes = codeOut_->forward(code);
  out.segLocalLogits = upsample(segLocal_->forward(code));
  return out;
}

int64_t countParameters(torch::nn::Module& module) {
  int64_t n = 0;
  for (const auto& p : module.parameters())
    if (p.requires_grad()) n += p.numel();
  return n;
}

int64_t measureDetectorFlops(DetectorNet& net, const DetectorConfig& config) {
  torch::NoGradGuard noGrad;
  bool wasTraining = net->is_training();
  net->eval();
  auto device = net->parameters().front().device();
  MacCounter counter;
  net->forward(torch::zeros({1, 3, config.inputHeight, config.inputWidth}, device),
               torch::zeros({1, 2, config.inputHeight, config.inputWidth}, device));
  net->train(wasTraining);
  return 2 * counter.macs();
}

}  // namespace dtf::nets
