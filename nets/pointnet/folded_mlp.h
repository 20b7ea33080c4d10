// The inference form of a set abstraction's shared MLP. In eval mode each 1x1 convolution and
// the batch norm after it are one affine map, so the layer becomes a single matrix product on
// channel-last rows (y = relu(x W^T + b)), with no layout permutes and no separate batch-norm
// pass. On the pose network that is about 1.3 times faster than the Conv2d path on two threads
// and 1.7 times on one (tests/bench/pointnet_bench.cpp); training keeps the modules as they are.
#pragma once
#include <torch/torch.h>

#include <vector>

namespace dtf::nets {

struct FoldedLayer {
  torch::Tensor weightT;  // in x out: the convolution's weight scaled by the batch norm, transposed
  torch::Tensor bias;     // out
};

// Folds every (Conv2d 1x1, BatchNorm2d, ReLU) triple of `mlp` with the batch norms' running
// statistics. Throws std::invalid_argument if the Sequential is not made of such triples.
std::vector<FoldedLayer> foldConvBatchNorm(const torch::nn::Sequential& mlp);

// Layers 1..end of a folded MLP on rows R x C: each a matrix product, bias and ReLU in place.
torch::Tensor runFoldedLayers(torch::Tensor rows, const std::vector<FoldedLayer>& layers, size_t first);

}  // namespace dtf::nets
