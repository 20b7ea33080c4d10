// A module's weights made constant for a scope: autograd then differentiates only with respect to
// what the caller optimises (points, pose, codes), not every weight, and nothing piles up in the
// weights' .grad. Restores each weight's flag when the scope ends.
//
// Toggling is not thread-safe, so code that differentiates through a shared model from several
// threads freezes it once, outside them; a guard constructed on an already frozen module does
// nothing (it only reads the flags), so nested guards are free.
#pragma once
#include <torch/torch.h>

#include <vector>

namespace dtf::nets {

class FrozenWeights {
 public:
  explicit FrozenWeights(torch::nn::Module& module) {
    for (torch::Tensor& p : module.parameters())
      if (p.requires_grad()) thawed_.push_back(p);
    for (torch::Tensor& p : thawed_) p.set_requires_grad(false);
  }
  ~FrozenWeights() {
    for (torch::Tensor& p : thawed_) p.set_requires_grad(true);
  }
  FrozenWeights(const FrozenWeights&) = delete;
  FrozenWeights& operator=(const FrozenWeights&) = delete;

 private:
  std::vector<torch::Tensor> thawed_;  // the weights this guard froze
};

}  // namespace dtf::nets
