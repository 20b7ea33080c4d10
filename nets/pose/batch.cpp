#include "nets/pose/batch.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "core/common/error.h"

namespace dtf::nets {

namespace {
torch::Tensor matrixTensor(const Eigen::Matrix3d& m) {
  torch::Tensor t = torch::empty({3, 3});
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) t[r][c] = static_cast<float>(m(r, c));
  return t;
}
torch::Tensor vectorTensor(const Eigen::Vector3d& v) {
  return torch::tensor({static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())});
}
}  // namespace

PoseBatch makePoseBatch(const std::vector<const PoseTrainingSample*>& samples, int64_t pointsPerObject,
                        const std::map<std::string, std::vector<Eigen::Vector3f>>& modelPoints, int64_t modelPointCount,
                        const PoseFieldLink* field, std::vector<std::mt19937>& generators, torch::Device device) {
  if (generators.size() != samples.size())
    throw std::invalid_argument("makePoseBatch: " + std::to_string(generators.size()) + " generators for " +
                                std::to_string(samples.size()) + " samples");
  std::vector<torch::Tensor> pts, R, t, size, model, v, tpl;
  std::vector<int64_t> cat;
  std::vector<uint8_t> sym;
  for (size_t i = 0; i < samples.size(); ++i) {
    const PoseTrainingSample* s = samples[i];
    std::mt19937& rng = generators[i];
    pts.push_back(resamplePoints(s->points, pointsPerObject, rng));
    R.push_back(matrixTensor(s->pose.R));
    t.push_back(vectorTensor(s->pose.t));
    size.push_back(vectorTensor(s->pose.size));
    cat.push_back(categoryIndex(s->category));
    sym.push_back(s->symmetric ? 1 : 0);
    auto it = modelPoints.find(s->instance);
    if (it == modelPoints.end() || static_cast<int64_t>(it->second.size()) < modelPointCount)
      throw InputError(s->instance, "no model points for this instance (is its .ply in instances/?)");
    model.push_back(resamplePoints(it->second, modelPointCount, rng));
    if (field) {
      v.push_back(field->deformationCode(s->instance).cpu());
      tpl.push_back(field->templatePoints[categoryIndex(s->category)].cpu().unsqueeze(0));
    }
  }
  PoseBatch b;
  b.points = torch::cat(pts).to(device);
  b.category = torch::tensor(cat, torch::kLong).to(device);
  b.R = torch::stack(R).to(device);
  b.t = torch::stack(t).to(device);
  b.size = torch::stack(size).to(device);
  b.symmetric = torch::tensor(std::vector<int64_t>(sym.begin(), sym.end())).to(torch::kBool).to(device);
  b.modelPoints = torch::cat(model).to(device);
  if (field) {
    b.g = field->categoryCodes.index_select(0, b.category.to(field->categoryCodes.device())).to(device);
    b.v = torch::cat(v).to(device);
    b.templatePoints = torch::cat(tpl).to(device);
  }
  return b;
}

}  // namespace dtf::nets
