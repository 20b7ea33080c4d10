#include "nets/pointnet/folded_mlp.h"

#include <stdexcept>
#include <string>

namespace dtf::nets {

std::vector<FoldedLayer> foldConvBatchNorm(const torch::nn::Sequential& mlp) {
  if (mlp->size() % 3 != 0)
    throw std::invalid_argument("foldConvBatchNorm: expected (Conv2d, BatchNorm2d, ReLU) triples, got " +
                                std::to_string(mlp->size()) + " modules");
  // No NoGradGuard: with gradients on (eval mode inside a loss) the fold stays differentiable.
  std::vector<FoldedLayer> layers;
  for (size_t i = 0; i < mlp->size(); i += 3) {
    auto conv = mlp->ptr(i)->as<torch::nn::Conv2d>();
    auto bn = mlp->ptr(i + 1)->as<torch::nn::BatchNorm2d>();
    if (!conv || !bn || conv->weight.size(2) != 1 || conv->weight.size(3) != 1)
      throw std::invalid_argument("foldConvBatchNorm: module " + std::to_string(i) +
                                  " is not a 1x1 Conv2d followed by a BatchNorm2d");
    torch::Tensor w = conv->weight.reshape({conv->weight.size(0), conv->weight.size(1)});  // out x in
    torch::Tensor scale = bn->weight / (bn->running_var + bn->options.eps()).sqrt();
    torch::Tensor bias = bn->bias - bn->running_mean * scale;
    if (conv->bias.defined()) bias = bias + conv->bias * scale;
    layers.push_back({(w * scale.unsqueeze(1)).t().contiguous(), bias.contiguous()});
  }
  return layers;
}

torch::Tensor runFoldedLayers(torch::Tensor rows, const std::vector<FoldedLayer>& layers, size_t first) {
  for (size_t i = first; i < layers.size(); ++i) rows = torch::addmm(layers[i].bias, rows, layers[i].weightT).clamp_min_(0);
  return rows;
}

}  // namespace dtf::nets
