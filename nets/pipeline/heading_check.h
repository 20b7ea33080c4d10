// The pipeline's heading check: each camera and laptop is turned about its up axis to the heading
// at which its own shape (the category template deformed by the object's code) fits the observed
// points best (core/field/heading_search.h). Mugs get a local version of it: only headings near
// the pose stage's. Runs after the category check and before refinement, which starts from its
// heading.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/field/field_weights.h"
#include "core/field/heading_search.h"
#include "core/geometry/object_pose.h"
#include "nets/field/model.h"
#include "nets/pose/inference.h"

namespace dtf::nets {

// The local search's defaults: 0, +-8 and +-16 degrees, then 4 and 2 degree turns around the best
// two; a residual 5% below the pose stage's heading's is enough to turn.
field::HeadingSearchOptions localHeadingSearch();

struct HeadingCheckOptions {
  bool enabled = false;
  // Mugs are left out: their heading rests on the handle, a few percent of the points, and the
  // search turned more mugs away from the truth than towards it (docs/HISTORY.md).
  std::vector<Category> categories{Category::Camera, Category::Laptop};
  field::HeadingSearchOptions search;
  // The local check, on or off by itself: the pose stage gets a mug's up axis right and its
  // heading roughly (docs/HISTORY.md), so a search that only looks within +-16 degrees of it and
  // takes any clearly better fit can correct the heading without the all-round search's risk of
  // turning to another handle-less side.
  bool localEnabled = false;
  std::vector<Category> localCategories{Category::Mug};
  field::HeadingSearchOptions localSearch = localHeadingSearch();
  // The field for the plain evaluator; exported from the field model when null. Callers that
  // run many frames export it once (plainFieldWeights).
  std::shared_ptr<const field::FieldWeights> weights;
};

// Turns poses[i] of each query of one of options.categories (when enabled) or of
// options.localCategories (when localEnabled) where the search finds a clearly better heading;
// the others are left as they are. The searches run on torch's intra-op
// threads. Returns how many poses changed.
int checkHeadings(FieldModel& field, const std::vector<PoseQuery>& queries, std::vector<ObjectPose>& poses,
                  const HeadingCheckOptions& options);

}  // namespace dtf::nets
