#include "nets/pipeline/refine_sdf_alignment.h"

#include <algorithm>
#include <random>

#include "nets/training/frozen_weights.h"

namespace dtf::nets {

namespace {
torch::Device fieldDevice(FieldModel& field) { return field.net->categoryCodes.device(); }


torch::Tensor pointsTensor(const std::vector<Eigen::Vector3f>& points, torch::Device device) {
  torch::Tensor t = torch::empty({static_cast<int64_t>(points.size()), 3});
  auto a = t.accessor<float, 2>();
  for (size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) a[i][k] = points[i][k];
  return t.to(device);
}

torch::Tensor matrix(const Eigen::Matrix3d& m, torch::Device device) {
  torch::Tensor t = torch::empty({3, 3});
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t[r][c] = static_cast<float>(m(r, c));
  return t.to(device);
}

torch::Tensor codeTensor(const std::vector<float>& code, int64_t dim, torch::Device device) {
  torch::Tensor t = torch::zeros({1, dim});
  for (int64_t i = 0; i < dim && i < static_cast<int64_t>(code.size()); ++i) t[0][i] = code[i];
  return t.to(device);
}

// SDF of observed points p (N x 3, camera) under R (3x3), t (3), scale s (scalar tensor).
torch::Tensor sdfOfObserved(FieldModel& field, const torch::Tensor& p, const torch::Tensor& R, const torch::Tensor& t,
                            const torch::Tensor& s, const torch::Tensor& v, const torch::Tensor& g) {
  // Row form of x = R^T (p - t) / s.
  torch::Tensor x = torch::matmul(p - t, R) / s;
  return field.net->deformedSdf(x, v, g).sdf;
}
}  // namespace

double fieldFitLoss(FieldModel& field, Category category, const std::vector<float>& deformCode,
                    const std::vector<Eigen::Vector3f>& points, const ObjectPose& pose, double clamp,
                    std::vector<float>* residuals) {
  torch::NoGradGuard noGrad;
  const torch::Device d = fieldDevice(field);
  torch::Tensor g = field.net->categoryCodes.index({categoryIndex(category)}).unsqueeze(0).detach();
  torch::Tensor v = codeTensor(deformCode, field.net->deformCodes.size(1), d);
  torch::Tensor t = torch::tensor({(float)pose.t.x(), (float)pose.t.y(), (float)pose.t.z()}).to(d);
  torch::Tensor s = torch::tensor(static_cast<float>(pose.scale())).to(d);
  torch::Tensor r = sdfOfObserved(field, pointsTensor(points, d), matrix(pose.R, d), t, s, v, g).abs();
  if (residuals) {
    torch::Tensor c = r.cpu().contiguous();
    residuals->assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  }
  return r.clamp_max(clamp).mean().item<double>();
}

SdfAlignmentResult alignToField(FieldModel& field, Category category, const std::vector<float>& deformCode,
                                const std::vector<Eigen::Vector3f>& allPoints, const ObjectPose& start,
                                const SdfAlignmentOptions& o) {
  const torch::Device d = fieldDevice(field);
  // It differentiates through the field but never updates it: with the weights frozen, backward
  // skips their gradients (29% of the refinement's time).
  const FrozenWeights frozen(*field.net);
  std::vector<Eigen::Vector3f> points = allPoints;
  if (static_cast<int>(points.size()) > o.maxPoints) {
    std::mt19937 rng(5);
    std::shuffle(points.begin(), points.end(), rng);
    points.resize(o.maxPoints);
  }
  torch::Tensor p = pointsTensor(points, d);
  torch::Tensor g = field.net->categoryCodes.index({categoryIndex(category)}).unsqueeze(0).detach();
  torch::Tensor v0 = codeTensor(deformCode, field.net->deformCodes.size(1), d);
  torch::Tensor R0 = matrix(start.R, d);
  const double s0 = start.scale();
  torch::Tensor t0 = torch::tensor({(float)start.t.x(), (float)start.t.y(), (float)start.t.z()}).to(d);

  // Updates in canonical units (translation divided by the scale) so one learning rate fits all.
  torch::Tensor w = torch::zeros({3}, torch::TensorOptions(d).requires_grad(true));
  torch::Tensor dt = torch::zeros({3}, torch::TensorOptions(d).requires_grad(true));
  torch::Tensor ds = torch::zeros({}, torch::TensorOptions(d).requires_grad(o.optimiseScale));
  torch::Tensor v = v0.clone().set_requires_grad(o.optimiseCode);
  std::vector<torch::optim::OptimizerParamGroup> groups;
  std::vector<torch::Tensor> poseParams{w, dt};
  if (o.optimiseScale) poseParams.push_back(ds);
  groups.emplace_back(poseParams, std::make_unique<torch::optim::AdamOptions>(o.learningRate));
  if (o.optimiseCode)
    groups.emplace_back(std::vector<torch::Tensor>{v}, std::make_unique<torch::optim::AdamOptions>(o.codeLearningRate));
  torch::optim::Adam adam(std::move(groups), torch::optim::AdamOptions(o.learningRate));

  auto transform = [&](torch::Tensor& R, torch::Tensor& t, torch::Tensor& s) {
    torch::Tensor K = torch::stack({torch::stack({torch::zeros_like(w[0]), -w[2], w[1]}), torch::stack({w[2], torch::zeros_like(w[0]), -w[0]}),
                      torch::stack({-w[1], w[0], torch::zeros_like(w[0])})});
    R = torch::matmul(R0, torch::linalg::matrix_exp(K));
    s = s0 * torch::exp(ds);
    t = t0 + s0 * dt;
  };
  SdfAlignmentResult res;
  res.initialLoss = fieldFitLoss(field, category, deformCode, points, start, o.residualClamp);
  for (int step = 0; step < o.steps; ++step) {
    torch::Tensor R, t, s;
    transform(R, t, s);
    torch::Tensor r = sdfOfObserved(field, p, R, t, s, v, g).abs().clamp_max(o.residualClamp).mean();
    torch::Tensor loss = r;
    if (o.optimiseCode) loss = loss + o.codeRegularisation * (v - v0).pow(2).sum();
    adam.zero_grad();
    loss.backward();
    adam.step();
  }
  torch::NoGradGuard noGrad;
  torch::Tensor R, t, s;
  transform(R, t, s);
  R = R.cpu().to(torch::kDouble);
  t = t.cpu().to(torch::kDouble);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) res.pose.R(r, c) = R[r][c].item<double>();
    res.pose.t(r) = t[r].item<double>();
  }
  res.pose.size = start.size * (s.item<double>() / s0);
  torch::Tensor vc = v.detach().cpu().contiguous();
  res.deformCode.assign(vc.data_ptr<float>(), vc.data_ptr<float>() + vc.numel());
  res.finalLoss = fieldFitLoss(field, category, res.deformCode, points, res.pose, o.residualClamp);
  return res;
}

}  // namespace dtf::nets
