// The deformable template field of DTF-Net (paper section 3.2): a template network T(p, z) -> s
// shared by all six categories, a deformation network D(p, v) -> (o, ds), one template code z and
// one deformation code v per training instance, and the category template codes g_i = mean of the
// category's z. The shape of an instance is SDF(p) = T(p + o, g_i) + ds.
#pragma once
#include <torch/torch.h>

#include <string>
#include <vector>

#include "core/common/category.h"
#include "nets/field/config.h"
#include "nets/field/mlp.h"

namespace dtf::nets {

// What the field says about a batch of points under a deformation code.
struct DeformedSdf {
  torch::Tensor sdf;         // [N] T(p + o, g) + ds
  torch::Tensor offset;      // [N, 3] o
  torch::Tensor correction;  // [N] ds
};

class DeformableTemplateFieldImpl : public torch::nn::Module {
 public:
  DeformableTemplateFieldImpl(const FieldConfig& config, int numInstances);

  // T(p, z): points [N, 3], codes [N, Cz] or [1, Cz] -> [N].
  torch::Tensor templateSdf(const torch::Tensor& points, const torch::Tensor& templateCodes);
  // The full field: points [N, 3], v [N, Cv] or [1, Cv], g [N, Cz] or [1, Cz].
  DeformedSdf deformedSdf(const torch::Tensor& points, const torch::Tensor& deformCodes,
                          const torch::Tensor& categoryCodes);

  // g_i = mean of z over the instances of category i (categoryIndex per instance); a category
  // without instances keeps a zero code.
  void updateCategoryCodes(const std::vector<int>& categoryIndexOfInstance);

  FieldConfig config;
  CodedMlp templateNet{nullptr};
  CodedMlp deformNet{nullptr};
  torch::Tensor templateCodes;  // z, [I, Cz] parameter
  torch::Tensor deformCodes;    // v, [I, Cv] parameter
  torch::Tensor categoryCodes;  // g, [6, Cz] buffer
};
TORCH_MODULE(DeformableTemplateField);

// A trained (or training) field with the names and categories of its instances.
struct FieldModel {
  FieldModel(const FieldConfig& config, std::vector<std::string> names, std::vector<Category> categories);

  int instanceIndex(const std::string& name) const;  // -1 when unknown
  std::vector<int> categoryIndices() const;

  DeformableTemplateField net;
  std::vector<std::string> names;
  std::vector<Category> categories;
};

// Compares a prediction and a target through clamp * tanh(s / clamp): like DeepSDF's clamped L1,
// it spends the capacity near the surface, but its gradient never vanishes, so a far-off
// prediction of the wrong sign is still pulled back.
torch::Tensor clampedL1(const torch::Tensor& predicted, const torch::Tensor& target, float clamp);

}  // namespace dtf::nets
