// 3D IoU of two object boxes in the three variants found in the literature (docs/PROTOCOL.md
// section 4), so that numbers can be compared with published ones and with the true overlap.
#pragma once
#include <optional>
#include <string>

#include "core/geometry/object_pose.h"

namespace dtf {

enum class IouMode {
  Nocs,   // the NOCS evaluation code's computation, bug included (see boxIou3d)
  Aabb,   // camera-frame axis-aligned boxes of the transformed corners (the usual fix)
  Exact,  // true intersection volume of the two oriented boxes over their union
};

// "nocs", "aabb", "exact"; nullopt otherwise.
std::optional<IouMode> iouModeFromName(const std::string& name);
const char* iouModeName(IouMode mode);

// IoU in 0..1 of the boxes of a and b (no symmetry handling; see symmetricBoxIou3d).
//   Nocs: the corners go into a 3 x 8 array and NOCS takes max/min over axis 0, i.e. over the
//     three coordinates of each corner, not over the corners. Each "box" is then 8 pairs
//     (min, max) = (smallest, largest coordinate of corner i); the "intersection" is the product
//     over the 8 corners of the overlap of the two pairs (0 if any overlap is negative) and each
//     "volume" the product of the 8 spans. This is not a volume at all, but published numbers
//     (NOCS, and the methods that reuse its script, DTF-Net included) were computed with it.
//     The corner order is boxCorners'. A zero "union" gives 0 (NOCS would give NaN).
//   Aabb: min/max per coordinate over the 8 corners, then the ordinary box IoU.
//   Exact: boxIntersectionVolume / (volume a + volume b - intersection).
double boxIou3d(const ObjectPose& a, const ObjectPose& b, IouMode mode);

}  // namespace dtf
