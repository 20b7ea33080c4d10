#include "core/nocs/mug_handle_visibility.h"

#include "core/data/scene_ground_truth.h"

namespace dtf {

namespace {
// Half a coord.png quantisation step (1/255) and a little more, so that the body's own surface
// pixels on the +x side, stored rounded, are not counted as handle.
constexpr double kMargin = 0.004;
}  // namespace

int mugHandlePixelCount(const std::vector<Eigen::Vector3d>& nocs, const Eigen::Vector3d& extents) {
  if (!(extents.norm() > 0)) return 0;
  const Eigen::Vector3d e = extents / extents.norm();
  const double bodyEnd = -0.5 * e.x() + e.z();  // far side of the body from the box's -x face
  if (bodyEnd >= 0.5 * e.x()) return 0;         // no room for a handle: the box is no wider than the body
  int count = 0;
  for (const Eigen::Vector3d& p : nocs)
    if (p.x() > bodyEnd + kMargin) ++count;
  return count;
}

bool mugHandleVisibleFromNocs(const std::vector<Eigen::Vector3d>& nocs, const Eigen::Vector3d& extents) {
  return mugHandlePixelCount(nocs, extents) >= SceneGroundTruthOptions{}.minHandlePixels;
}

}  // namespace dtf
