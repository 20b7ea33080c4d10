#include <gtest/gtest.h>
#include <torch/torch.h>

#include "nets/pose/rotation.h"

using namespace dtf;
using namespace dtf::nets;

namespace {
void expectProperRotations(const torch::Tensor& R) {
  torch::Tensor eye = torch::eye(3, torch::kFloat).expand({R.size(0), 3, 3});
  torch::Tensor err = (torch::matmul(R, R.transpose(1, 2)) - eye).abs().max();
  EXPECT_LT(err.item<float>(), 1e-4);
  torch::Tensor det = torch::linalg::det(R);
  EXPECT_LT((det - 1).abs().max().item<float>(), 1e-4);
  EXPECT_FALSE(torch::isnan(R).any().item<bool>());
}
}  // namespace

TEST(PoseRotation, RandomNineNumbersGiveProperRotations) {
  torch::manual_seed(11);
  expectProperRotations(nineToRotation(torch::randn({256, 9}) * 10));
}

TEST(PoseRotation, DegenerateInputsGiveProperRotations) {
  torch::Tensor zeros = torch::zeros({1, 9});
  torch::Tensor rank1 = torch::tensor({1.f, 2.f, 3.f, 2.f, 4.f, 6.f, 3.f, 6.f, 9.f}).reshape({1, 9});
  torch::Tensor reflection = torch::diag(torch::tensor({1.f, 1.f, -1.f})).reshape({1, 9});
  torch::Tensor negIdentity = -torch::eye(3).reshape({1, 9});
  expectProperRotations(nineToRotation(torch::cat({zeros, rank1, reflection, negIdentity})));
}

TEST(PoseRotation, RotationIsAFixedPointAndNoiseIsProjectedBack) {
  // A rotation maps to itself; a slightly perturbed one maps back close to it.
  float c = std::cos(0.7f), s = std::sin(0.7f);
  torch::Tensor R = torch::tensor({c, 0.f, s, 0.f, 1.f, 0.f, -s, 0.f, c}).reshape({1, 3, 3});
  EXPECT_LT((nineToRotation(R.reshape({1, 9})) - R).abs().max().item<float>(), 1e-5);
  torch::manual_seed(2);
  torch::Tensor noisy = R + 0.01 * torch::randn({1, 3, 3});
  EXPECT_LT((nineToRotation(noisy.reshape({1, 9})) - R).abs().max().item<float>(), 0.03);
}

TEST(PoseRotation, GradientsAreFinite) {
  torch::manual_seed(4);
  torch::Tensor x = torch::randn({8, 9}, torch::requires_grad());
  nineToRotation(x).select(2, 0).sum().backward();
  EXPECT_TRUE(torch::isfinite(x.grad()).all().item<bool>());
}
