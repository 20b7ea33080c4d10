// The PointNet++ encoder of the pose regression (paper 3.3): two set-abstraction levels and a
// global one over the normalised observed points, then two branches: f_r (rotation features)
// and f_ts (size and translation features). Sized for a CPU by default (512 points in,
// 128 and 32 centroids, widths 32-64-128).
#pragma once
#include <torch/torch.h>

#include "nets/pointnet/set_abstraction.h"

namespace dtf::nets {

struct PointNetEncoderOptions {
  int64_t sa1Centroids = 128, sa2Centroids = 32, neighbours = 32;
  double sa1Radius = 0.1, sa2Radius = 0.2;  // in normalised units (points / category diagonal)
  int64_t width = 32;        // SA1 widths w,w,2w; SA2 2w,2w,4w; global 4w,8w
  int64_t featureDim = 128;  // size of f_r and of f_ts
};

struct PointNetFeatures {
  torch::Tensor fr;   // B x featureDim
  torch::Tensor fts;  // B x featureDim
};

class PointNetEncoderImpl : public torch::nn::Module {
 public:
  explicit PointNetEncoderImpl(const PointNetEncoderOptions& options);
  // points: B x N x 3, already centred and scaled (see PoseNetwork).
  PointNetFeatures forward(const torch::Tensor& points);

 private:
  SetAbstraction sa1_{nullptr}, sa2_{nullptr}, global_{nullptr};
  torch::nn::Sequential rotationBranch_{nullptr}, sizeTranslationBranch_{nullptr};
};
TORCH_MODULE(PointNetEncoder);

}  // namespace dtf::nets
