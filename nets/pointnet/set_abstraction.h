// One PointNet++ set-abstraction level (Qi et al. 2017): sample centroids by farthest-point
// sampling, group each centroid's ball neighbourhood (coordinates relative to the centroid, plus
// the neighbours' features), run a shared MLP (1x1 convolutions) and max-pool over the group.
// With centroids == 0 it is the global level: one group holding every point, centred at 0.
#pragma once
#include <torch/torch.h>

#include <vector>

namespace dtf::nets {

struct SetAbstractionOptions {
  int64_t centroids = 128;   // 0 = global level
  double radius = 0.1;       // ball radius in the (normalised) input units
  int64_t neighbours = 32;   // k of the ball query
  int64_t inChannels = 0;    // per-point feature channels coming in (0 = coordinates only)
  std::vector<int64_t> widths{32, 32, 64};  // the shared MLP; the last is the output channels
};

struct SetAbstractionOutput {
  torch::Tensor xyz;       // B x M x 3 centroid coordinates (B x 1 x 3 zeros for the global level)
  torch::Tensor features;  // B x M x C_out
};

class SetAbstractionImpl : public torch::nn::Module {
 public:
  explicit SetAbstractionImpl(const SetAbstractionOptions& options);
  // xyz B x N x 3, features B x N x C_in or undefined when inChannels == 0.
  // In eval mode this runs the folded inference form (nets/pointnet/folded_mlp.h) unless
  // setFoldedInference(false) asks for the modules as they are; both give the same numbers
  // to float rounding.
  SetAbstractionOutput forward(const torch::Tensor& xyz, const torch::Tensor& features);
  int64_t outChannels() const { return options_.widths.back(); }
  void setFoldedInference(bool on) { foldedInference_ = on; }

 private:
  SetAbstractionOutput forwardFolded(const torch::Tensor& xyz, const torch::Tensor& features);

  SetAbstractionOptions options_;
  bool foldedInference_ = true;
  torch::nn::Sequential mlp_{nullptr};
};
TORCH_MODULE(SetAbstraction);

// The three levels of the project's PointNet++ encoders (the pose network's and the point
// classifier's): SA1 on the coordinates with widths w,w,2w; SA2 with 2w,2w,4w; the global level
// with 4w,8w.
struct PointNetLevels {
  SetAbstractionOptions sa1, sa2, global;
};
PointNetLevels pointNetLevels(int64_t sa1Centroids, double sa1Radius, int64_t sa2Centroids, double sa2Radius,
                              int64_t neighbours, int64_t width);

}  // namespace dtf::nets
