#include "nets/pointnet/set_abstraction.h"


#include "nets/pointnet/folded_mlp.h"
#include "nets/pointnet/sampling.h"

namespace dtf::nets {

SetAbstractionImpl::SetAbstractionImpl(const SetAbstractionOptions& options) : options_(options) {
  mlp_ = torch::nn::Sequential();
  int64_t in = options.inChannels + 3;
  for (int64_t w : options.widths) {
    // Conv2d 1x1 over (group member, centroid) = the MLP shared by every point of every group.
    mlp_->push_back(torch::nn::Conv2d(torch::nn::Conv2dOptions(in, w, 1).bias(false)));
    mlp_->push_back(torch::nn::BatchNorm2d(w));
    mlp_->push_back(torch::nn::ReLU());
    in = w;
  }
  register_module("mlp", mlp_);
}

SetAbstractionOutput SetAbstractionImpl::forwardFolded(const torch::Tensor& xyz, const torch::Tensor& features) {
  // Folded on every call (a few small tensors, once per batch): a cached fold would go stale
  // when the weights or running statistics change.
  const std::vector<FoldedLayer> layers = foldConvBatchNorm(mlp_);
  const int64_t B = xyz.size(0), N = xyz.size(1);
  const FoldedLayer& first = layers[0];
  const int64_t out1 = first.bias.size(0);
  // The first layer is linear in [coordinates, features]. With relative coordinates,
  // W (p - c) + V f = (W p + V f) - W c, so it runs once on the N points instead of on every
  // member of every group, and the groups gather its output.
  torch::Tensor wXyz = first.weightT.slice(0, 0, 3);
  torch::Tensor pointTerm = torch::mm(xyz.reshape({B * N, 3}), wXyz);
  if (features.defined())
    pointTerm.addmm_(features.reshape({B * N, features.size(2)}), first.weightT.slice(0, 3));
  pointTerm = pointTerm.reshape({B, N, out1});
  const int64_t outC = options_.widths.back();
  if (options_.centroids == 0) {
    torch::Tensor h = (pointTerm + first.bias).clamp_min_(0).reshape({B * N, out1});
    h = runFoldedLayers(h, layers, 1).reshape({B, N, outC});
    return {torch::zeros({B, 1, 3}, xyz.options()), h.amax(1, true)};
  }
  torch::Tensor centres = gatherPoints(xyz, farthestPointSample(xyz, options_.centroids));
  torch::Tensor nbr = ballQuery(xyz, centres, options_.radius, options_.neighbours);
  const int64_t M = centres.size(1), k = nbr.size(2);
  torch::Tensor centreTerm = torch::mm(centres.reshape({B * M, 3}), wXyz).sub_(first.bias).reshape({B, M, 1, out1});
  torch::Tensor h = gatherPoints(pointTerm, nbr).sub_(centreTerm).clamp_min_(0).reshape({B * M * k, out1});
  h = runFoldedLayers(h, layers, 1).reshape({B, M, k, outC});
  return {centres, h.amax(2)};
}

SetAbstractionOutput SetAbstractionImpl::forward(const torch::Tensor& xyz, const torch::Tensor& features) {
  if (!is_training() && foldedInference_) return forwardFolded(xyz, features);
  const int64_t B = xyz.size(0);
  torch::Tensor grouped;  // B x M x k x (3 + C)
  torch::Tensor centres;
  if (options_.centroids == 0) {
    centres = torch::zeros({B, 1, 3}, xyz.options());
    grouped = features.defined() ? torch::cat({xyz, features}, -1).unsqueeze(1) : xyz.unsqueeze(1);
  } else {
    torch::Tensor idx = farthestPointSample(xyz, options_.centroids);
    centres = gatherPoints(xyz, idx);
    torch::Tensor nbr = ballQuery(xyz, centres, options_.radius, options_.neighbours);
    // Relative coordinates make the local feature translation-invariant (PointNet++'s grouping).
    torch::Tensor rel = gatherPoints(xyz, nbr) - centres.unsqueeze(2);
    grouped = features.defined() ? torch::cat({rel, gatherPoints(features, nbr)}, -1) : rel;
  }
  // B x (3 + C) x M x k for the 1x1 convolutions, then max over the group members.
  torch::Tensor h = mlp_->forward(grouped.permute({0, 3, 1, 2}).contiguous());
  // Inference takes the values only (amax): max() also finds the indices and costs 10x more
  // here. Training keeps max(), whose gradient goes to one member where several tie.
  torch::Tensor pooled = is_training() ? std::get<0>(h.max(3)) : h.amax(3);  // B x C_out x M
  return {centres, pooled.permute({0, 2, 1}).contiguous()};
}

PointNetLevels pointNetLevels(int64_t sa1Centroids, double sa1Radius, int64_t sa2Centroids, double sa2Radius,
                              int64_t neighbours, int64_t w) {
  PointNetLevels l;
  l.sa1.centroids = sa1Centroids;
  l.sa1.radius = sa1Radius;
  l.sa1.neighbours = neighbours;
  l.sa1.inChannels = 0;
  l.sa1.widths = {w, w, 2 * w};
  l.sa2.centroids = sa2Centroids;
  l.sa2.radius = sa2Radius;
  l.sa2.neighbours = neighbours;
  l.sa2.inChannels = 2 * w;
  l.sa2.widths = {2 * w, 2 * w, 4 * w};
  l.global.centroids = 0;
  l.global.inChannels = 4 * w;
  l.global.widths = {4 * w, 8 * w};
  return l;
}

}  // namespace dtf::nets
