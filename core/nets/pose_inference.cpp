#include "core/nets/pose_inference.h"

#include <random>
#include <stdexcept>

#include "core/nets/pose_batch.h"

namespace dtf::nets {

namespace {
torch::Tensor codeTensor(const std::vector<float>& code, int64_t dim, const char* what) {
  if (static_cast<int64_t>(code.size()) != dim)
    throw std::invalid_argument(std::string("estimatePoses: ") + what + " code has " + std::to_string(code.size()) +
                                " numbers, the pose network needs " + std::to_string(dim));
  return torch::from_blob(const_cast<float*>(code.data()), {1, dim}, torch::kFloat).clone();
}
}  // namespace

std::vector<ObjectPose> estimatePoses(PoseNetwork& net, const std::vector<PoseQuery>& queries, uint32_t seed) {
  if (queries.empty()) return {};
  torch::NoGradGuard noGrad;
  net->eval();
  const torch::Device device = net->meanSizes().device();
  std::mt19937 rng(seed);
  std::vector<torch::Tensor> pts, g, v;
  std::vector<int64_t> cat;
  for (const PoseQuery& q : queries) {
    pts.push_back(resamplePoints(q.points, net->config().points, rng));
    cat.push_back(categoryIndex(q.category));
    if (net->usesCodes()) {
      g.push_back(codeTensor(q.templateCode, net->templateCodeDim(), "template"));
      v.push_back(codeTensor(q.deformCode, net->deformationCodeDim(), "deformation"));
    }
  }
  PoseOutput out = net->forward(torch::cat(pts).to(device), torch::tensor(cat, torch::kLong).to(device),
                                g.empty() ? torch::Tensor() : torch::cat(g).to(device),
                                v.empty() ? torch::Tensor() : torch::cat(v).to(device));
  torch::Tensor R = out.R.cpu().to(torch::kDouble), t = out.t.cpu().to(torch::kDouble), s = out.size.cpu().to(torch::kDouble);
  std::vector<ObjectPose> poses(queries.size());
  for (size_t i = 0; i < queries.size(); ++i) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) poses[i].R(r, c) = R[i][r][c].item<double>();
      poses[i].t(r) = t[i][r].item<double>();
      poses[i].size(r) = std::max(1e-3, s[i][r].item<double>());
    }
  }
  return poses;
}

}  // namespace dtf::nets
