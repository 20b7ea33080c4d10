#include "nets/classifier/network.h"

#include <random>

#include "core/common/category.h"
#include "nets/pointnet/cloud_input.h"

namespace dtf::nets {

PointClassifierImpl::PointClassifierImpl(const PointClassifierConfig& config) : config_(config) {
  const PointClassifierEncoder& e = config.encoder;
  const int64_t w = e.width;
  const PointNetLevels l = pointNetLevels(e.sa1Centroids, e.sa1Radius, e.sa2Centroids, e.sa2Radius, e.neighbours, w);
  sa1_ = register_module("sa1", SetAbstraction(l.sa1));
  sa2_ = register_module("sa2", SetAbstraction(l.sa2));
  global_ = register_module("sa_global", SetAbstraction(l.global));
  head_ = register_module("head", torch::nn::Sequential(torch::nn::Linear(8 * w, e.headWidth),
                                                        torch::nn::LayerNorm(torch::nn::LayerNormOptions({e.headWidth})),
                                                        torch::nn::ReLU(), torch::nn::Linear(e.headWidth, config.classes())));
}

torch::Tensor PointClassifierImpl::forward(const torch::Tensor& points) {
  // The median, not the mean: a mask that took in a strip of table moves the mean off the object.
  torch::Tensor centre = std::get<0>(points.median(1, /*keepdim=*/true));
  torch::Tensor x = (points - centre) / config_.scaleM;
  SetAbstractionOutput l1 = sa1_->forward(x, torch::Tensor());
  SetAbstractionOutput l2 = sa2_->forward(l1.xyz, l1.features);
  return head_->forward(global_->forward(l2.xyz, l2.features).features.squeeze(1));
}

std::vector<CategoryProbabilities> classifyPoints(PointClassifier& net,
                                                  const std::vector<std::vector<Eigen::Vector3f>>& clouds,
                                                  uint32_t seed) {
  if (clouds.empty()) return {};
  torch::NoGradGuard noGrad;
  net->eval();
  const torch::Device device = net->parameters().front().device();
  std::vector<torch::Tensor> batch;
  for (const auto& c : clouds) {
    std::mt19937 rng(cloudSeed(seed, c));
    batch.push_back(resamplePoints(c, net->config().points, rng));
  }
  torch::Tensor p = torch::softmax(net->forward(torch::cat(batch).to(device)), 1).cpu().contiguous();
  std::vector<CategoryProbabilities> out(clouds.size());
  auto a = p.accessor<float, 2>();
  for (size_t i = 0; i < clouds.size(); ++i) {
    out[i].fill(0.0f);
    for (int k = 0; k < net->config().classes(); ++k) out[i][static_cast<size_t>(k)] = a[static_cast<int64_t>(i)][k];
  }
  return out;
}

}  // namespace dtf::nets
