#include "nets/pipeline/point_category.h"

#include <algorithm>

#include "core/common/error.h"
#include "nets/classifier/model_io.h"

namespace dtf::nets {

Category chooseCategoryByPoints(Category detected, const CategoryProbabilities& p, const PointCategoryOptions& o) {
  const size_t best = static_cast<size_t>(std::max_element(p.begin(), p.end()) - p.begin());
  if (p[best] < o.minProbability) return detected;
  return best == kDistractorClass ? Category::Distractor : kCategories[best];
}

}  // namespace dtf::nets
