#include "core/data/metric_shape.h"

#include <stdexcept>

namespace dtf {

MetricShape buildMetricShape(Category category, const ShapeParams& params) {
  switch (category) {
    case Category::Bottle: return buildBottle(params);
    case Category::Bowl: return buildBowl(params);
    case Category::Camera: return buildCamera(params);
    case Category::Can: return buildCan(params);
    case Category::Laptop: return buildLaptop(params);
    case Category::Mug: return buildMug(params);
    default: throw std::invalid_argument("buildMetricShape: no shapes for " + categoryName(category));
  }
}

}  // namespace dtf
