#include "core/nets/pointnet_encoder.h"

namespace dtf::nets {

namespace {
torch::nn::Sequential branch(int64_t in, int64_t out) {
  return torch::nn::Sequential(torch::nn::Linear(in, out), torch::nn::LayerNorm(torch::nn::LayerNormOptions({out})),
                               torch::nn::ReLU());
}
}  // namespace

PointNetEncoderImpl::PointNetEncoderImpl(const PointNetEncoderOptions& o) {
  const int64_t w = o.width;
  SetAbstractionOptions a1;
  a1.centroids = o.sa1Centroids;
  a1.radius = o.sa1Radius;
  a1.neighbours = o.neighbours;
  a1.inChannels = 0;
  a1.widths = {w, w, 2 * w};
  SetAbstractionOptions a2;
  a2.centroids = o.sa2Centroids;
  a2.radius = o.sa2Radius;
  a2.neighbours = o.neighbours;
  a2.inChannels = 2 * w;
  a2.widths = {2 * w, 2 * w, 4 * w};
  SetAbstractionOptions g;
  g.centroids = 0;
  g.inChannels = 4 * w;
  g.widths = {4 * w, 8 * w};
  sa1_ = register_module("sa1", SetAbstraction(a1));
  sa2_ = register_module("sa2", SetAbstraction(a2));
  global_ = register_module("sa_global", SetAbstraction(g));  // "global" is a TorchScript keyword: unloadable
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
