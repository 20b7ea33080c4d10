// The detector's losses (paper Section 3.4): focal loss on the keypoint heatmap (alpha 2, beta 4,
// CenterNet), Gaussian-weighted L2 on the deformation-feature map, and binary cross-entropy on the
// fused segmentation S = sigmoid(S_g) * sigmoid(S_l).
#pragma once
#include <torch/torch.h>

#include "nets/detector/config.h"
#include "nets/detector/network.h"

namespace dtf::nets {

// -1/M sum (1-p)^a log p at keypoints (target 1) and (1-y)^b p^a log(1-p) elsewhere; M = number
// of keypoints (at least 1). logits and target: same shape.
torch::Tensor heatmapFocalLoss(const torch::Tensor& logits, const torch::Tensor& target, double alpha = 2,
                               double beta = 4);

// sum_p w(p) mean_c (V - T)^2 / sum_p w(p); zero when no pixel has a weight.
// codes, target: [B, D, h, w]; weight: [B, 1, h, w].
torch::Tensor codeMapLoss(const torch::Tensor& codes, const torch::Tensor& target, const torch::Tensor& weight);

// Mean binary cross-entropy of S = sigmoid(g) * sigmoid(l) against target in {0, 1}, computed in
// log space (log S = logsigmoid(g) + logsigmoid(l)) so that it stays finite.
torch::Tensor fusedSegmentationLoss(const torch::Tensor& globalLogits, const torch::Tensor& localLogits,
                                    const torch::Tensor& target);

struct DetectorLosses {
  torch::Tensor total, heatmap, code, seg;
};

// The weighted sum with the config's weights {k, v, seg}.
DetectorLosses detectorLosses(const DetectorOutput& out, const torch::Tensor& heatmapTarget,
                              const torch::Tensor& codeTarget, const torch::Tensor& codeWeight,
                              const torch::Tensor& segTarget, const DetectorConfig& config);

}  // namespace dtf::nets
