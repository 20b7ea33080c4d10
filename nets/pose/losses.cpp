#include "nets/pose/losses.h"

#include <torch/torch.h>

namespace dtf::nets {

namespace {
// x B x M x 3 (rows) -> scale R x + t.
torch::Tensor place(const torch::Tensor& x, const torch::Tensor& R, const torch::Tensor& t, const torch::Tensor& size) {
  torch::Tensor scale = size.norm(2, 1, true).unsqueeze(2);  // B x 1 x 1
  return torch::matmul(x, R.transpose(1, 2)) * scale + t.unsqueeze(1);
}
}  // namespace

torch::Tensor poseChamferLoss(const torch::Tensor& modelPoints, const torch::Tensor& Rtrue, const torch::Tensor& tTrue,
                              const torch::Tensor& sizeTrue, const torch::Tensor& Rpred, const torch::Tensor& tPred,
                              const torch::Tensor& sizePred) {
  torch::Tensor a = place(modelPoints, Rtrue, tTrue, sizeTrue);
  torch::Tensor b = place(modelPoints, Rpred, tPred, sizePred);
  // Squared distances, clamped before the square root so its gradient stays finite at 0.
  torch::Tensor d2 = (a.unsqueeze(2) - b.unsqueeze(1)).pow(2).sum(-1);  // B x M x M
  return std::get<0>(d2.min(2)).clamp_min(1e-12).sqrt().mean();
}

torch::Tensor rotationL1Loss(const torch::Tensor& Rtrue, const torch::Tensor& Rpred, const torch::Tensor& symmetric) {
  torch::Tensor full = (Rtrue - Rpred).abs().sum({1, 2}) / 3.0;
  torch::Tensor yOnly = (Rtrue.select(2, 1) - Rpred.select(2, 1)).abs().sum(1);
  return torch::where(symmetric, yOnly, full).mean();
}

torch::Tensor rawRotationLoss(const torch::Tensor& Rtrue, const torch::Tensor& nine, const torch::Tensor& symmetric) {
  torch::Tensor full = (Rtrue - nine).pow(2).sum({1, 2}) / 3.0;
  torch::Tensor yOnly = (Rtrue.select(2, 1) - nine.select(2, 1)).pow(2).sum(1);
  return torch::where(symmetric, yOnly, full).mean();
}

torch::Tensor shapeInvariantLoss(const TemplateSdf& templateSdf, const torch::Tensor& templatePoints,
                                 const torch::Tensor& Rtrue, const torch::Tensor& g, const torch::Tensor& codeShift,
                                 double jitter) {
  torch::Tensor x = torch::cat({templatePoints, templatePoints + jitter * torch::randn_like(templatePoints)}, 1);
  torch::Tensor target;
  {
    torch::NoGradGuard noGrad;
    target = templateSdf(x, g);
  }
  torch::Tensor rotated = torch::matmul(x, Rtrue.transpose(1, 2));  // R x, as rows
  return (templateSdf(rotated, g + codeShift) - target).abs().mean();
}

}  // namespace dtf::nets
