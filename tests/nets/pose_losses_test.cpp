#include <gtest/gtest.h>
#include <torch/torch.h>

#include "nets/pose/losses.h"

using namespace dtf;
using namespace dtf::nets;

namespace {
torch::Tensor rotY(float a) {
  return torch::tensor({std::cos(a), 0.f, std::sin(a), 0.f, 1.f, 0.f, -std::sin(a), 0.f, std::cos(a)}).reshape({1, 3, 3});
}
torch::Tensor rotX(float a) {
  return torch::tensor({1.f, 0.f, 0.f, 0.f, std::cos(a), -std::sin(a), 0.f, std::sin(a), std::cos(a)}).reshape({1, 3, 3});
}
// An ellipsoid-like SDF whose semi-axes are 0.3 + code: anisotropic, so rotations change it.
torch::Tensor ellipsoidSdf(const torch::Tensor& p, const torch::Tensor& code) {
  torch::Tensor axes = (0.3 + code.slice(1, 0, 3)).unsqueeze(1);  // B x 1 x 3
  return ((p / axes).norm(2, -1) - 1) * std::get<0>(axes.min(-1));
}
}  // namespace

TEST(PoseLosses, ChamferIsZeroAtTheTruthAndGrowsWithTranslation) {
  torch::manual_seed(1);
  torch::Tensor x = torch::rand({1, 64, 3}) - 0.5;
  torch::Tensor R = rotY(0.3), t = torch::tensor({0.f, 0.f, 1.f}).reshape({1, 3}), s = torch::tensor({0.1f, 0.2f, 0.1f}).reshape({1, 3});
  EXPECT_NEAR(poseChamferLoss(x, R, t, s, R, t, s).item<float>(), 0.0f, 1e-5);
  torch::Tensor moved = t + torch::tensor({0.05f, 0.f, 0.f}).reshape({1, 3});
  float d = poseChamferLoss(x, R, t, s, R, moved, s).item<float>();
  EXPECT_GT(d, 0.02f);
  EXPECT_LT(d, 0.051f);  // never more than the shift itself
}

TEST(PoseLosses, RotationL1IgnoresTheSymmetryAxisAngle) {
  torch::Tensor a = rotY(0.0), b = rotY(1.0);
  EXPECT_NEAR(rotationL1Loss(a, b, torch::tensor({true})).item<float>(), 0.0f, 1e-6);
  EXPECT_GT(rotationL1Loss(a, b, torch::tensor({false})).item<float>(), 0.3f);
}

TEST(PoseLosses, ShapeInvariantLossVanishesForTheIdentityAndPullsTheCode) {
  torch::manual_seed(2);
  torch::Tensor code = torch::tensor({0.1f, 0.0f, 0.05f}).reshape({1, 3});
  // Surface points of the ellipsoid with semi-axes 0.4, 0.3, 0.35.
  torch::Tensor dir = torch::randn({1, 128, 3});
  dir = dir / dir.norm(2, -1, true);
  torch::Tensor pts = dir * torch::tensor({0.4f, 0.3f, 0.35f});
  torch::Tensor zero = torch::zeros({1, 3});
  EXPECT_NEAR(shapeInvariantLoss(ellipsoidSdf, pts, rotY(0.0), code, zero).item<float>(), 0.0f, 1e-5);
  // A rotation that swaps unequal axes cannot be matched by an unchanged code: positive loss,
  // and its gradient reaches the code shift (which is how f_r learns).
  torch::Tensor shift = torch::zeros({1, 3}, torch::requires_grad());
  torch::Tensor loss = shapeInvariantLoss(ellipsoidSdf, pts, rotX(1.2f), code, shift);
  EXPECT_GT(loss.item<float>(), 0.005f);
  loss.backward();
  EXPECT_GT(shift.grad().abs().sum().item<float>(), 0.0f);
}
