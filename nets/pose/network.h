// The pose regression module (paper 3.3): PointNet++ features of an object's observed points plus
// the field's template code g and deformation code v give its rotation, translation and size.
// Points are centred on their mean and divided by the category's mean box diagonal before the
// encoder (the "normaliser"), so the network sees objects of every size at a similar scale; the
// residual heads predict in those units: t = mean + diag * t_res, s = meanSize + diag * s_res.
#pragma once
#include <torch/torch.h>

#include "nets/pointnet/encoder.h"
#include "nets/pose/config.h"

namespace dtf::nets {

struct PoseOutput {
  torch::Tensor R;     // B x 3 x 3 object -> camera, proper rotations
  torch::Tensor t;     // B x 3 metres, camera frame (the box centre)
  torch::Tensor size;  // B x 3 metres, box extents along the object axes
  torch::Tensor fr;    // B x F rotation features (for the shape-invariant loss)
  torch::Tensor nine;  // B x 3 x 3 the rotation head's raw matrix, before the SVD projection
};

class PoseNetworkImpl : public torch::nn::Module {
 public:
  // templateCodeDim / deformationCodeDim: sizes of g and v (ignored when the config's
  // strategies.useCodes is false). Mean category sizes start at 1 m; set them from the data.
  PoseNetworkImpl(const PoseConfig& config, int64_t templateCodeDim, int64_t deformationCodeDim);

  // points B x N x 3 (camera frame, metres), category B int64 (index 0..5, categoryIndex),
  // g B x Zg and v B x Zv (undefined tensors when codes are not used).
  PoseOutput forward(const torch::Tensor& points, const torch::Tensor& category, const torch::Tensor& g,
                     const torch::Tensor& v);

  // f_r mapped to the template code's size, so that g + projectRotationFeature(f_r) is a code the
  // template network can decode (the shape-invariant loss, paper 3.4).
  torch::Tensor projectRotationFeature(const torch::Tensor& fr);

  void setMeanSizes(const torch::Tensor& sizes);  // 6 x 3 metres
  torch::Tensor meanSizes() const { return meanSizes_; }
  const PoseConfig& config() const { return config_; }
  // The field's code sizes this network was built for (whether or not the heads use them).
  int64_t templateCodeDim() const { return fieldGDim_; }
  int64_t deformationCodeDim() const { return fieldVDim_; }
  bool usesCodes() const { return gDim_ > 0 || vDim_ > 0; }

 private:
  PoseConfig config_;
  int64_t gDim_, vDim_, fieldGDim_, fieldVDim_;
  PointNetEncoder encoder_{nullptr};
  torch::nn::Sequential rotationHead_{nullptr}, sizeTranslationHead_{nullptr};
  torch::nn::Linear frToCode_{nullptr};
  torch::Tensor meanSizes_;
};
TORCH_MODULE(PoseNetwork);

}  // namespace dtf::nets
