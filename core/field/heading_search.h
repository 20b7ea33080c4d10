// The heading of an object without an axis of symmetry (camera, laptop, mug), chosen by how well
// its shape fits the observed points. The pose network finds the up axis of these objects well
// and their heading (the turn about that axis) less well (docs/HISTORY.md), since a mug's handle,
// which alone fixes it, is a handful of the network's 512 points. The field sees every observed
// point: the shape turned to the right heading has them on its surface. (On noisy views a mug's handle is
// too few points even for this: the pipeline searches cameras and laptops only, see
// nets/pipeline/heading_check.h.)
//
// The search turns the pose about its own up axis through the box centre, and at each heading
// moves the shape (Gauss-Newton steps on the SDF, in the canonical frame) to where it best meets
// the points, because a turn about the box centre also moves an off-centre body (a mug's box
// centre is between its body and its handle). Coarse headings first, then finer ones around the
// best two. The pose stage's heading is kept unless another fits clearly better.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/field/field_evaluator.h"
#include "core/geometry/object_pose.h"

namespace dtf::field {

struct HeadingSearchOptions {
  int coarseHeadings = 12;    // headings tried all round (30 degrees apart)
  // Below 360: a local search, the coarse headings spread over this span centred on the pose
  // stage's heading (coarseSpanDeg / coarseHeadings apart) instead of all round.
  double coarseSpanDeg = 360;
  int fineRounds = 3;         // then +-half the step around the best two, this many times (15, 7.5, 3.75)
  size_t points = 256;        // observed points scored (every k-th)
  int translationSteps = 2;   // Gauss-Newton steps of the shape's position at each heading
  float clamp = 0.05f;        // |SDF| clamp of the residual (canonical units, diagonal 1)
  // Keep the pose stage's heading unless another's residual is below this fraction of its own.
  float switchRatio = 0.85f;
};

struct HeadingSearchResult {
  ObjectPose pose;            // the chosen heading and position (the input pose when kept)
  float residual = 0;         // mean clamped |SDF| at the chosen pose
  float startResidual = 0;    // the same at the input pose, position refitted
  bool changed = false;
  size_t evaluations = 0;     // SDF evaluations spent
};

// points: the observed object points in the camera frame. shape: the object's shape (its
// category's template deformed by its code). Fewer than 8 points: the input pose, unchanged.
HeadingSearchResult searchHeading(const FieldEvaluator& shape, const std::vector<Eigen::Vector3f>& points,
                                  const ObjectPose& pose, const HeadingSearchOptions& options = {});

}  // namespace dtf::field
