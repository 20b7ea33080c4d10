#include "nets/pose/network.h"

#include "core/common/category.h"
#include "nets/pose/rotation.h"

namespace dtf::nets {

namespace {
torch::nn::Sequential head(int64_t in, int64_t width, int64_t out) {
  torch::nn::Sequential s(torch::nn::Linear(in, width), torch::nn::ReLU(), torch::nn::Linear(width, width / 2),
                          torch::nn::ReLU(), torch::nn::Linear(width / 2, out));
  // Start near zero residuals (and, for rotation, near the identity below).
  auto last = s->ptr<torch::nn::LinearImpl>(4);
  torch::NoGradGuard noGrad;
  last->weight.mul_(0.1);
  last->bias.zero_();
  return s;
}
}  // namespace

PoseNetworkImpl::PoseNetworkImpl(const PoseConfig& config, int64_t templateCodeDim, int64_t deformationCodeDim)
    : config_(config),
      gDim_(config.strategies.useCodes && config.strategies.useTemplateCode ? templateCodeDim : 0),
      vDim_(config.strategies.useCodes && config.strategies.useDeformationCode ? deformationCodeDim : 0),
      fieldGDim_(templateCodeDim),
      fieldVDim_(deformationCodeDim) {
  encoder_ = register_module("encoder", PointNetEncoder(config.encoder));
  const int64_t f = config.encoder.featureDim;
  const int64_t cond = kNumCategories + gDim_ + vDim_;
  rotationHead_ = register_module("rotation_head", head(f + cond, config.headWidth, 9));
  sizeTranslationHead_ = register_module("size_translation_head", head(f + cond, config.headWidth, 6));
  frToCode_ = register_module("fr_to_code", torch::nn::Linear(f, std::max<int64_t>(templateCodeDim, 1)));
  meanSizes_ = register_buffer("mean_sizes", torch::ones({kNumCategories, 3}));
}

void PoseNetworkImpl::setMeanSizes(const torch::Tensor& sizes) {
  torch::NoGradGuard noGrad;
  meanSizes_.copy_(sizes.to(meanSizes_.device(), torch::kFloat).reshape({kNumCategories, 3}));
}

torch::Tensor PoseNetworkImpl::projectRotationFeature(const torch::Tensor& fr) { return frToCode_->forward(fr); }

PoseOutput PoseNetworkImpl::forward(const torch::Tensor& points, const torch::Tensor& category, const torch::Tensor& g,
                                    const torch::Tensor& v) {
  torch::Tensor meanSize = meanSizes_.index_select(0, category);                 // B x 3
  torch::Tensor diag = meanSize.norm(2, 1, true).clamp_min(1e-3);                // B x 1
  torch::Tensor centre = points.mean(1);                                         // B x 3
  const bool residual = config_.strategies.residual;
  // Direct regression sees uncentred points (it has to find the position itself).
  torch::Tensor normalised = (residual ? points - centre.unsqueeze(1) : points) / diag.unsqueeze(1);
  PointNetFeatures feats = encoder_->forward(normalised);

  std::vector<torch::Tensor> cond{torch::one_hot(category, kNumCategories).to(points.dtype())};
  if (gDim_ > 0) cond.push_back(g);
  if (vDim_ > 0) cond.push_back(v);
  torch::Tensor c = torch::cat(cond, 1);

  torch::Tensor nine = rotationHead_->forward(torch::cat({feats.fr, c}, 1));
  // The identity offset makes the untrained head start at a valid, well-conditioned matrix.
  nine = nine + torch::eye(3, points.options()).reshape({1, 9});
  PoseOutput out;
  out.R = nineToRotation(nine);
  out.nine = nine.reshape({-1, 3, 3});
  torch::Tensor ts = sizeTranslationHead_->forward(torch::cat({feats.fts, c}, 1));
  torch::Tensor tHead = ts.slice(1, 0, 3), sHead = ts.slice(1, 3, 6);
  if (residual) {
    out.t = centre + diag * tHead;
    out.size = meanSize + diag * sHead;
  } else {
    out.t = diag * tHead;
    out.size = sHead;
  }
  out.fr = feats.fr;
  return out;
}

}  // namespace dtf::nets
