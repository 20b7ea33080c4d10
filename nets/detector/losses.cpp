#include "nets/detector/losses.h"

namespace dtf::nets {

torch::Tensor heatmapFocalLoss(const torch::Tensor& logits, const torch::Tensor& target, double alpha, double beta) {
  auto p = torch::sigmoid(logits);
  auto logP = torch::nn::functional::logsigmoid(logits);
  auto logNotP = torch::nn::functional::logsigmoid(-logits);
  auto positive = (target >= 1.0f - 1e-6f).to(logits.dtype());
  auto negative = 1 - positive;
  auto posTerm = torch::pow(1 - p, alpha) * logP * positive;
  auto negTerm = torch::pow(1 - target, beta) * torch::pow(p, alpha) * logNotP * negative;
  auto count = positive.sum().clamp_min(1.0);
  return -(posTerm.sum() + negTerm.sum()) / count;
}

torch::Tensor codeMapLoss(const torch::Tensor& codes, const torch::Tensor& target, const torch::Tensor& weight) {
  auto perPixel = (codes - target).pow(2).mean(1, true);
  return (perPixel * weight).sum() / weight.sum().clamp_min(1e-6);
}

torch::Tensor fusedSegmentationLoss(const torch::Tensor& globalLogits, const torch::Tensor& localLogits,
                                    const torch::Tensor& target) {
  namespace F = torch::nn::functional;
  auto logS = F::logsigmoid(globalLogits) + F::logsigmoid(localLogits);
  // log(1 - S) = log(-expm1(log S)); keep log S a hair below 0 so the log stays finite.
  auto logNotS = torch::log(-torch::expm1(logS.clamp_max(-1e-6)));
  return -(target * logS + (1 - target) * logNotS).mean();
}

DetectorLosses detectorLosses(const DetectorOutput& out, const torch::Tensor& heatmapTarget,
                              const torch::Tensor& codeTarget, const torch::Tensor& codeWeight,
                              const torch::Tensor& segTarget, const DetectorConfig& config) {
  DetectorLosses l;
  l.heatmap = heatmapFocalLoss(out.heatmapLogits, heatmapTarget);
  l.code = codeMapLoss(out.codes, codeTarget, codeWeight);
  l.seg = fusedSegmentationLoss(out.segGlobalLogits, out.segLocalLogits, segTarget);
  l.total = config.weightHeatmap * l.heatmap + config.weightCode * l.code + config.weightSeg * l.seg;
  return l;
}

}  // namespace dtf::nets
