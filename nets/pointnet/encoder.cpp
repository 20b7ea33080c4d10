#include "nets/pointnet/encoder.h"

namespace dtf::nets {

namespace {
torch::nn::Sequential branch(int64_t in, int64_t out) {
  return torch::nn::Sequential(torch::nn::Linear(in, out), torch::nn::LayerNorm(torch::nn::LayerNormOptions({out})),
                               torch::nn::ReLU());
}
}  // namespace

PointNetEncoderImpl::PointNetEncoderImpl(const PointNetEncoderOptions& o) {
  const int64_t w = o.width;
  const PointNetLevels l = pointNetLevels(o.sa1Centroids, o.sa1Radius, o.sa2Centroids, o.sa2Radius, o.neighbours, w);
  sa1_ = register_module("sa1", SetAbstraction(l.sa1));
  sa2_ = register_module("sa2", SetAbstraction(l.sa2));
  global_ = register_module("sa_global", SetAbstraction(l.global));  // "global" is a TorchScript keyword: unloadable
  rotationBranch_ = register_module("rotation_branch", branch(8 * w, o.featureDim));
  sizeTranslationBranch_ = register_module("size_translation_branch", branch(8 * w, o.featureDim));
}

PointNetFeatures PointNetEncoderImpl::forward(const torch::Tensor& points) {
  SetAbstractionOutput l1 = sa1_->forward(points, torch::Tensor());
  SetAbstractionOutput l2 = sa2_->forward(l1.xyz, l1.features);
  torch::Tensor global = global_->forward(l2.xyz, l2.features).features.squeeze(1);  // B x 8w
  return {rotationBranch_->forward(global), sizeTranslationBranch_->forward(global)};
}

}  // namespace dtf::nets
