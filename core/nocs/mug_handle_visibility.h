// Whether a mug's handle is visible, decided from the canonical (NOCS) coordinates of its visible
// pixels, for frames whose ground truth has to be derived (no published gt_handle_visibility).
// The rule is the generator's (core/data/scene_ground_truth.cpp: the handle is visible when at
// least SceneGroundTruthOptions::minHandlePixels pixels show the handle part), with the handle part
// told apart geometrically, since a published frame has no part labels: the body is revolved
// about the y axis and the handle sticks out towards +x (docs/SHAPES.md; the NOCS mugs have theirs
// on +x too: categoryTurn in nocs_models.h), so the body's axis lies at x = -ex/2 + r with
// r = ez/2 (the handle does not widen the box in z), and a pixel whose coordinate lies beyond
// x = -ex/2 + 2r belongs to the handle. On the demo mugs this counts 360 and 521 handle pixels
// where the part labels count 369 and 553 (tests/core/nocs_frames_test.cpp).
#pragma once
#include <Eigen/Core>
#include <vector>

namespace dtf {

// Pixels of `nocs` (centred canonical coordinates, diagonal-1 scale) on the handle side of the
// body of a mug with canonical box extents `extents` (any scale: normalised to diagonal 1 here).
int mugHandlePixelCount(const std::vector<Eigen::Vector3d>& nocs, const Eigen::Vector3d& extents);

// mugHandlePixelCount >= the generator's minHandlePixels.
bool mugHandleVisibleFromNocs(const std::vector<Eigen::Vector3d>& nocs, const Eigen::Vector3d& extents);

}  // namespace dtf
