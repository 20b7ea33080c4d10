#include "nets/field/mlp.h"

namespace dtf::nets {

CodedMlpImpl::CodedMlpImpl(int codeDim, int width, int depth, int outDim, bool smallOutput) {
  const int inDim = 3 + codeDim;
  // With depth >= 3 the middle layer takes [h, p, code]; shallower nets have no room for a skip.
  skipLayer_ = depth >= 3 ? depth / 2 : -1;
  for (int i = 0; i < depth; ++i) {
    int in = i == 0 ? inDim : width + (i == skipLayer_ ? inDim : 0);
    layers_.push_back(register_module("hidden" + std::to_string(i), torch::nn::Linear(in, width)));
  }
  layers_.push_back(register_module("output", torch::nn::Linear(width, outDim)));
  if (smallOutput) {
    torch::NoGradGuard noGrad;
    layers_.back()->weight.uniform_(-1e-4, 1e-4);
    layers_.back()->bias.zero_();
  }
}

torch::Tensor CodedMlpImpl::forward(const torch::Tensor& points, const torch::Tensor& codes) {
  torch::Tensor c = codes.size(0) == 1 && points.size(0) != 1 ? codes.expand({points.size(0), codes.size(1)}) : codes;
  torch::Tensor input = torch::cat({points, c}, 1);
  torch::Tensor h = input;
  const int hidden = static_cast<int>(layers_.size()) - 1;
  for (int i = 0; i < hidden; ++i) {
    if (i == skipLayer_) h = torch::cat({h, input}, 1);
    h = torch::relu(layers_[i]->forward(h));
  }
  return layers_.back()->forward(h);
}

}  // namespace dtf::nets
