#include "nets/field/model.h"

namespace dtf::nets {

DeformableTemplateFieldImpl::DeformableTemplateFieldImpl(const FieldConfig& c, int numInstances) : config(c) {
  templateNet = register_module(
      "template", CodedMlp(c.templateCodeDim, c.templateWidth, c.templateDepth, 1, /*smallOutput=*/false));
  deformNet = register_module(
      "deformation", CodedMlp(c.deformCodeDim, c.deformWidth, c.deformDepth, 4, /*smallOutput=*/true));
  templateCodes = register_parameter("z", torch::randn({numInstances, c.templateCodeDim}) * c.codeInitStd);
  deformCodes = register_parameter("v", torch::randn({numInstances, c.deformCodeDim}) * c.codeInitStd);
  categoryCodes = register_buffer("g", torch::zeros({kNumCategories, c.templateCodeDim}));
}

torch::Tensor DeformableTemplateFieldImpl::templateSdf(const torch::Tensor& points, const torch::Tensor& z) {
  return templateNet->forward(points, z).squeeze(1);
}

DeformedSdf DeformableTemplateFieldImpl::deformedSdf(const torch::Tensor& points, const torch::Tensor& v,
                                                     const torch::Tensor& g) {
  torch::Tensor d = deformNet->forward(points, v);
  DeformedSdf out;
  out.offset = d.slice(1, 0, 3);
  out.correction = d.select(1, 3);
  out.sdf = templateSdf(points + out.offset, g) + out.correction;
  return out;
}

void DeformableTemplateFieldImpl::updateCategoryCodes(const std::vector<int>& categoryIndexOfInstance) {
  torch::NoGradGuard noGrad;
  torch::Tensor g = torch::zeros_like(categoryCodes);
  std::vector<int> counts(kNumCategories, 0);
  for (size_t i = 0; i < categoryIndexOfInstance.size(); ++i) {
    int k = categoryIndexOfInstance[i];
    if (k < 0 || k >= kNumCategories) continue;
    g[k] += templateCodes[static_cast<long>(i)];
    ++counts[k];
  }
  for (int k = 0; k < kNumCategories; ++k)
    if (counts[k] > 0) g[k] /= counts[k];
  categoryCodes.copy_(g);
}

FieldModel::FieldModel(const FieldConfig& config, std::vector<std::string> n, std::vector<Category> c)
    : net(config, static_cast<int>(n.size())), names(std::move(n)), categories(std::move(c)) {}

int FieldModel::instanceIndex(const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<int> FieldModel::categoryIndices() const {
  std::vector<int> out;
  for (Category c : categories) out.push_back(categoryIndex(c));
  return out;
}

torch::Tensor clampedL1(const torch::Tensor& predicted, const torch::Tensor& target, float clamp) {
  return (clamp * torch::tanh(predicted / clamp) - clamp * torch::tanh(target / clamp)).abs().mean();
}

}  // namespace dtf::nets
