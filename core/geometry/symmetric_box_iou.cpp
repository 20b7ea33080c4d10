#include "core/geometry/symmetric_box_iou.h"

#include <algorithm>
#include <cmath>

namespace dtf {

double symmetricBoxIou3d(const ObjectPose& predicted, const ObjectPose& truth, bool symmetric, IouMode mode) {
  if (!symmetric) return boxIou3d(predicted, truth, mode);
  constexpr int kSteps = 20;
  double best = 0;
  for (int i = 0; i < kSteps; ++i) {
    ObjectPose rotated = predicted;
    rotated.R = predicted.R * rotationAboutY(2 * M_PI * i / kSteps);
    best = std::max(best, boxIou3d(rotated, truth, mode));
  }
  return best;
}

}  // namespace dtf
