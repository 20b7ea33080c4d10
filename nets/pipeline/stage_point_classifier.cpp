// The point classifier stage of estimateObjects (nets/pipeline/point_category.h).
#include <algorithm>

#include "core/detection/object_points.h"
#include "nets/pipeline/estimation_stages.h"

namespace dtf::nets {

void nameByPoints(FrameEstimate& e) {
  const PipelineOptions& o = e.options;
  // The classifier sees the points trimmed with the widest category's radius, so that a bottle
  // the detector called a can is not cut to a can's height before it is looked at.
  float widest = 0;
  for (Category c : kCategories) widest = std::max(widest, e.trimRadius(c));
  std::vector<std::vector<Eigen::Vector3f>> clouds;
  std::vector<size_t> which;
  for (size_t k = 0; k < e.detections.size(); ++k) {
    if (static_cast<int>(e.masked[k].size()) < o.minPoints) continue;
    clouds.push_back(o.trimMaskBleed ? keepPointsNearMedian(e.masked[k], widest, static_cast<size_t>(o.minPoints))
                                     : e.masked[k]);
    which.push_back(k);
  }
  std::vector<CategoryProbabilities> p = classifyPoints(*o.pointCategory.classifier, clouds);
  for (size_t i = 0; i < which.size(); ++i) {
    e.named[which[i]] = chooseCategoryByPoints(e.named[which[i]], p[i], o.pointCategory);
    e.probabilities[which[i]] = p[i];
  }
}

}  // namespace dtf::nets
