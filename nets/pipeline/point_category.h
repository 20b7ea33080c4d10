// The pipeline's point classifier check: before the pose stage, each detection's points (its
// mask's depth, trimmed with the widest category's radius so no category is cut short) go
// through the point classifier (nets/classifier/network.h); where it gives another category a
// probability of at least minProbability, the object is renamed and posed as that category; where
// a classifier with the distractor class is that sure the points are a distractor, the detection
// is dropped. The object's score becomes the detector's times the classifier's probability of the
// category it keeps, so that objects the points do not support rank below those they do.
// Unlike the category check (nets/pipeline/category_check.h), which poses and fits every plausible
// category's shapes, it costs one small batched network pass per frame.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/common/category.h"
#include "nets/classifier/network.h"

namespace dtf::nets {

struct PointCategoryOptions {
  // Off when null.
  std::shared_ptr<PointClassifier> classifier;
  // The classifier overrides the detector only when this sure: the detector is right on most
  // objects, and a wrong switch costs as much as a wrong name.
  float minProbability = 0.9f;
  // Multiply each object's detector score by the classifier's probability of its category: it
  // raised NOCS IoU50 on validation (docs/HISTORY.md).
  bool weightScores = true;
};

// The category to use: `detected` unless the classifier's most probable class is another with at
// least options.minProbability. Category::Distractor (drop the detection) when that class is the
// distractor class.
Category chooseCategoryByPoints(Category detected, const CategoryProbabilities& probabilities,
                                const PointCategoryOptions& options);

}  // namespace dtf::nets
