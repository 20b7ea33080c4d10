// The shapes a category is known by, for telling which category's shape explains a set of points:
// its template (g with v = 0) and each of its training instances (g with the instance's v), as
// libtorch-free evaluators. One template alone is not enough: a category's mean shape can be far
// from every real one (the can's template is not a can).
#pragma once
#include <Eigen/Core>
#include <array>
#include <memory>
#include <mutex>
#include <vector>

#include "core/common/category.h"
#include "core/field/field_evaluator.h"
#include "core/field/field_weights.h"

namespace dtf::field {

class CategoryShapeSet {
 public:
  explicit CategoryShapeSet(std::shared_ptr<const FieldWeights> weights);

  // The mean of min(|SDF|, clamp) over `canonical` (points in the category's canonical frame) for
  // the best-fitting of the category's shapes. Coarse to fine, because the shapes of a category
  // differ by far more than the fit of its good ones does: every shape is scored on 32 of the
  // points, and only the 3 best of those on all of them. Empty points: clamp.
  float bestFitResidual(Category category, const std::vector<Eigen::Vector3f>& canonical, float clamp) const;

  // Template plus training instances (built on first use, then cached; thread-safe).
  size_t shapeCount(Category category) const { return shapes(category).size(); }
  const std::shared_ptr<const FieldWeights>& weights() const { return weights_; }

 private:
  const std::vector<FieldEvaluator>& shapes(Category category) const;

  std::shared_ptr<const FieldWeights> weights_;
  // Built per category on first use: each evaluator holds its own copy of both networks
  // (~0.4 MB), and most frames ask for two or three categories.
  mutable std::array<std::once_flag, kNumCategories> built_;
  mutable std::array<std::vector<FieldEvaluator>, kNumCategories> shapes_;
};

}  // namespace dtf::field
