// The MLP both halves of the field are made of: a point p (3) and a code (C) in, `outDim` numbers
// out, with [p, code] re-injected at the middle hidden layer as DeepSDF does (it keeps the code's
// influence from washing out in deeper layers). ReLU activations: the cheapest on a CPU.
#pragma once
#include <torch/torch.h>

#include <vector>

namespace dtf::nets {

class CodedMlpImpl : public torch::nn::Module {
 public:
  // depth hidden layers of `width`; smallOutput initialises the output layer near zero (the
  // deformation network starts as the identity map).
  CodedMlpImpl(int codeDim, int width, int depth, int outDim, bool smallOutput);

  // points [N, 3], codes [N, C] or [1, C] (broadcast) -> [N, outDim].
  torch::Tensor forward(const torch::Tensor& points, const torch::Tensor& codes);

  // Hidden layers in order, then the output layer (for the plain weight export).
  const std::vector<torch::nn::Linear>& layers() const { return layers_; }
  // Index of the layer whose input is [h, p, code] instead of h.
  int skipLayer() const { return skipLayer_; }

 private:
  std::vector<torch::nn::Linear> layers_;
  int skipLayer_ = -1;
};
TORCH_MODULE(CodedMlp);

}  // namespace dtf::nets
