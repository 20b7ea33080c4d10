#include "core/geometry/sdf_thickness.h"

#include <algorithm>
#include <limits>

namespace dtf {

float thicknessAlongInwardNormal(const PointSdf& sdf, const Eigen::Vector3f& p, const Eigen::Vector3f& outwardNormal,
                                 const SdfThicknessOptions& options) {
  const float infinity = std::numeric_limits<float>::infinity();
  const Eigen::Vector3f in = -outwardNormal;
  // Entry: the first t >= 0 inside (a mesh point sits a little off the zero level set; one that
  // is inside by |d| has the surface about |d| behind it).
  float d = sdf(p);
  float entry = std::min(d, 0.f);
  while (d >= 0) {
    entry += std::max(d, options.minStep);
    if (entry > options.entryReach) return infinity;
    d = sdf(p + entry * in);
  }
  // Exit: march while inside; the sign change lies within the last step.
  float t = std::max(entry, 0.f);
  while (d < 0) {
    const float step = std::max(-d, options.minStep);
    if (t + step - entry > options.maxThickness) return infinity;
    t += step;
    d = sdf(p + t * in);
  }
  return t - entry;
}

}  // namespace dtf
