#include "nets/pose/inference.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "nets/pose/batch.h"

namespace dtf::nets {

namespace {
torch::Tensor codeTensor(const std::vector<float>& code, int64_t dim, const char* what) {
  if (static_cast<int64_t>(code.size()) != dim)
    throw std::invalid_argument(std::string("estimatePoses: ") + what + " code has " + std::to_string(code.size()) +
                                " numbers, the pose network needs " + std::to_string(dim));
  return torch::from_blob(const_cast<float*>(code.data()), {1, dim}, torch::kFloat).clone();
}

// Angle between two rotations, or between their y axes for a category symmetric about y.
double rotationGap(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, bool aboutY) {
  if (aboutY) return std::acos(std::clamp(a.col(1).normalized().dot(b.col(1).normalized()), -1.0, 1.0));
  return std::acos(std::clamp(((a * b.transpose()).trace() - 1) / 2, -1.0, 1.0));
}
}  // namespace

ObjectPose combinePoseEstimates(const std::vector<ObjectPose>& poses, Category category) {
  if (poses.empty()) throw std::invalid_argument("combinePoseEstimates: no estimates");
  if (poses.size() == 1) return poses[0];
  const bool aboutY = isAxisSymmetric(category);
  size_t medoid = 0;
  double bestSum = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poses.size(); ++i) {
    double sum = 0;
    for (size_t j = 0; j < poses.size(); ++j) sum += rotationGap(poses[i].R, poses[j].R, aboutY);
    if (sum < bestSum) bestSum = sum, medoid = i;
  }
  const double inlierRad = 15.0 * M_PI / 180.0;
  Eigen::Matrix3d rotationSum = Eigen::Matrix3d::Zero();
  Eigen::Vector3d tSum = Eigen::Vector3d::Zero(), sizeSum = Eigen::Vector3d::Zero();
  int count = 0;
  for (const ObjectPose& p : poses) {
    if (rotationGap(p.R, poses[medoid].R, aboutY) > inlierRad) continue;
    rotationSum += p.R, tSum += p.t, sizeSum += p.size, ++count;
  }
  ObjectPose out = poses[medoid];
  out.t = tSum / count;
  out.size = sizeSum / count;
  if (!aboutY) {
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(rotationSum, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
    out.R = svd.matrixU() * d * svd.matrixV().transpose();
  }
  return out;
}

std::vector<ObjectPose> estimatePoses(PoseNetwork& net, const std::vector<PoseQuery>& queries, uint32_t seed,
                                      int subsets) {
  if (subsets < 1) throw std::invalid_argument("estimatePoses: subsets must be at least 1");
  if (queries.empty()) return {};
  torch::NoGradGuard noGrad;
  net->eval();
  const torch::Device device = net->meanSizes().device();
  std::vector<torch::Tensor> pts, g, v;
  std::vector<int64_t> cat;
  for (const PoseQuery& q : queries) {
    torch::Tensor gq, vq;  // the same codes for each of the object's subsets
    if (net->usesCodes()) {
      gq = codeTensor(q.templateCode, net->templateCodeDim(), "template");
      vq = codeTensor(q.deformCode, net->deformationCodeDim(), "deformation");
    }
    for (int j = 0; j < subsets; ++j) {
      std::mt19937 rng(cloudSeed(seed + 104729u * static_cast<uint32_t>(j), q.points));
      pts.push_back(resamplePoints(q.points, net->config().points, rng));
      cat.push_back(categoryIndex(q.category));
      if (gq.defined()) g.push_back(gq), v.push_back(vq);
    }
  }
  PoseOutput out = net->forward(torch::cat(pts).to(device), torch::tensor(cat, torch::kLong).to(device),
                                g.empty() ? torch::Tensor() : torch::cat(g).to(device),
                                v.empty() ? torch::Tensor() : torch::cat(v).to(device));
  torch::Tensor R = out.R.cpu().to(torch::kDouble).contiguous(), t = out.t.cpu().to(torch::kDouble).contiguous(),
                s = out.size.cpu().to(torch::kDouble).contiguous();
  auto Ra = R.accessor<double, 3>();
  auto ta = t.accessor<double, 2>(), sa = s.accessor<double, 2>();
  std::vector<ObjectPose> poses(queries.size());
  for (size_t i = 0; i < queries.size(); ++i) {
    std::vector<ObjectPose> estimates(static_cast<size_t>(subsets));
    for (int j = 0; j < subsets; ++j) {
      const int64_t b = static_cast<int64_t>(i) * subsets + j;
      ObjectPose& e = estimates[static_cast<size_t>(j)];
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) e.R(r, c) = Ra[b][r][c];
        e.t(r) = ta[b][r];
        e.size(r) = std::max(1e-3, sa[b][r]);
      }
    }
    poses[i] = combinePoseEstimates(estimates, queries[i].category);
  }
  return poses;
}

}  // namespace dtf::nets
