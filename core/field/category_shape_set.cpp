#include "core/field/category_shape_set.h"

#include <algorithm>
#include <numeric>

#include "core/common/error.h"
#include "core/field/sdf_fit_residual.h"

namespace dtf::field {
namespace {
// The smallest screen that named objects as scoring every shape on every point did, on the
// validation split (docs/HISTORY.md); fewer points cost no less (the evaluator pads to 32).
constexpr size_t kScreenPoints = 32, kShortlist = 3;
}  // namespace

CategoryShapeSet::CategoryShapeSet(std::shared_ptr<const FieldWeights> weights) : weights_(std::move(weights)) {
  if (!weights_) throw InputError("category shape set", "no field weights");
}

const std::vector<FieldEvaluator>& CategoryShapeSet::shapes(Category category) const {
  const int c = categoryIndex(category);
  if (c < 0) throw InputError("category shape set", "the distractor class has no shapes");
  std::call_once(built_[static_cast<size_t>(c)], [&] {
    const FieldWeights& w = *weights_;
    std::vector<FieldEvaluator>& out = shapes_[static_cast<size_t>(c)];
    out.emplace_back(w, deformedTemplate(w, category, {}));
    for (int i : w.instancesOf(category)) out.emplace_back(w, instanceShape(w, i));
  });
  return shapes_[static_cast<size_t>(c)];
}

float CategoryShapeSet::bestFitResidual(Category category, const std::vector<Eigen::Vector3f>& canonical,
                                        float clamp) const {
  if (canonical.empty()) return clamp;
  const std::vector<FieldEvaluator>& all = shapes(category);
  std::vector<float> sdf;
  if (all.size() <= kShortlist || canonical.size() <= kScreenPoints) {
    float best = clamp;
    for (const FieldEvaluator& f : all) {
      f.sdf(canonical, sdf);
      best = std::min(best, clampedMeanAbs(sdf, clamp));
    }
    return best;
  }
  // Every k-th point screens, the rest complete the shortlisted shapes' means.
  const size_t stride = canonical.size() / kScreenPoints;
  std::vector<Eigen::Vector3f> screen, rest;
  for (size_t i = 0; i < canonical.size(); ++i)
    (i % stride == 0 && screen.size() < kScreenPoints ? screen : rest).push_back(canonical[i]);
  std::vector<float> screened(all.size());
  for (size_t k = 0; k < all.size(); ++k) {
    all[k].sdf(screen, sdf);
    screened[k] = clampedMeanAbs(sdf, clamp);
  }
  std::vector<size_t> order(all.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::partial_sort(order.begin(), order.begin() + kShortlist, order.end(),
                    [&](size_t a, size_t b) { return screened[a] < screened[b]; });
  float best = clamp;
  const double n = static_cast<double>(canonical.size());
  for (size_t j = 0; j < kShortlist; ++j) {
    const size_t k = order[j];
    all[k].sdf(rest, sdf);
    const double restSum = clampedMeanAbs(sdf, clamp) * static_cast<double>(rest.size());
    best = std::min(best, static_cast<float>((screened[k] * static_cast<double>(screen.size()) + restSum) / n));
  }
  return best;
}

}  // namespace dtf::field
