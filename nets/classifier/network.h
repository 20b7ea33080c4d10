// A second opinion on an object's category from its points alone. The detector names objects from a
// receptive field smaller than most of them and confuses look-alikes (docs/HISTORY.md); the masked
// depth holds what the image patch does not: the object's whole metric shape (a bottle's neck, a
// mug's open top and handle, a can's height). A small PointNet++ (two set-abstraction levels and a
// global one) reads the points, centred on their median and divided by one scale for all
// categories, and gives a probability for each of the six categories, and optionally for "a
// distractor, none of the six" (the clutter the detector sometimes fires on). It runs before the
// pose stage, so a renamed object is posed as what it is (nets/pipeline/point_category.h).
#pragma once
#include <torch/torch.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/common/category.h"
#include "nets/classifier/config.h"
#include "nets/pointnet/set_abstraction.h"

namespace dtf::nets {

// kCategories order, then [kDistractorClass]: "none of the six" (0 from a six-class model).
using CategoryProbabilities = std::array<float, 7>;
constexpr size_t kDistractorClass = 6;
// The class index of a category: categoryIndex, and kDistractorClass for Category::Distractor.
inline int pointClassIndex(Category c) { return c == Category::Distractor ? static_cast<int>(kDistractorClass) : categoryIndex(c); }

class PointClassifierImpl : public torch::nn::Module {
 public:
  explicit PointClassifierImpl(const PointClassifierConfig& config);
  // points B x N x 3 (camera frame, metres). Returns B x config().classes() logits.
  torch::Tensor forward(const torch::Tensor& points);
  const PointClassifierConfig& config() const { return config_; }

 private:
  PointClassifierConfig config_;
  SetAbstraction sa1_{nullptr}, sa2_{nullptr}, global_{nullptr};
  torch::nn::Sequential head_{nullptr};
};
TORCH_MODULE(PointClassifier);

// Softmax probabilities of each cloud (one batched pass; each resampled to config().points with a
// generator seeded by `seed` and the cloud itself (cloudSeed), so a cloud classifies the same
// every run, whatever else is in the batch). An empty cloud throws std::invalid_argument. (A
// mean over four subsets, like the pose stage's, measured no better on validation.)
std::vector<CategoryProbabilities> classifyPoints(PointClassifier& net,
                                                  const std::vector<std::vector<Eigen::Vector3f>>& clouds,
                                                  uint32_t seed = 17);

}  // namespace dtf::nets
