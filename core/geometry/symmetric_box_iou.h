// 3D IoU with the protocol's symmetry rule: for an object symmetric about its y axis, the
// prediction is rotated about its own y axis by 2 pi i / 20, i = 0..19, and the best IoU is kept.
#pragma once
#include "core/geometry/box_iou.h"

namespace dtf {

// predicted, truth: the two boxes; symmetric: isAxisSymmetric(category, truth's handle visibility).
double symmetricBoxIou3d(const ObjectPose& predicted, const ObjectPose& truth, bool symmetric, IouMode mode);

}  // namespace dtf
