#include "core/nets/pipeline_point_category.h"

#include <algorithm>

#include "core/common/error.h"
#include "core/nets/point_classifier_io.h"

namespace dtf::nets {

Category chooseCategoryByPoints(Category detected, const CategoryProbabilities& p, const PointCategoryOptions& o) {
  const size_t best = static_cast<size_t>(std::max_element(p.begin(), p.end()) - p.begin());
  if (p[best] < o.minProbability) return detected;
  return best == kDistractorClass ? Category::Distractor : kCategories[best];
}

std::shared_ptr<PointClassifier> pointClassifierFor(const std::string& mode, const std::string& dir,
                                                    const std::string& option) {
  if (mode == "off") return nullptr;
  if (mode != "on") throw InputError(option, "must be on or off, got '" + mode + "'");
  return std::make_shared<PointClassifier>(loadPointClassifier(dir));
}

}  // namespace dtf::nets
