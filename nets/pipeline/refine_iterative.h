// IR, the iterative refinement of the paper's 4.2: align the reconstructed shape to the observed
// points through the field's SDF (nets/pipeline/refine_sdf_alignment.h), update the pose and the code, keep the
// points the aligned shape explains (|SDF| below a threshold: mask leaks and background drop out),
// re-run the pose regression on those updated points, keep whichever pose the field fits better,
// and repeat.
#pragma once
#include <vector>

#include "nets/field/model.h"
#include "nets/pipeline/refine_sdf_alignment.h"
#include "nets/pose/inference.h"

namespace dtf::nets {

// How each iteration aligns and picks its points; how many iterations run, and how many point
// subsets the re-run regression reads, are refinePose's arguments (the pipeline's own options).
struct RefineOptions {
  SdfAlignmentOptions alignment;
  double inlierThreshold = 0.04;  // canonical units (diagonal 1)
  int minInliers = 32;            // fewer inliers than this: keep every point
  // The observed points the refinement judges fits by (losses, inliers, the re-run regression):
  // every k-th of the mask's, at most this many. A mask holds up to tens of thousands, and
  // evaluating the field on all of them several times an iteration was half the refinement's
  // time, for a mean that a few thousand give as well.
  int maxPoints = 2048;
};

struct RefineResult {
  ObjectPose pose;
  std::vector<float> deformCode;
  double initialLoss = 0, finalLoss = 0;  // fieldFitLoss on all observed points
  int inliers = 0;
};

// query: the object's observed points, category and codes (g may be empty when the pose network
// uses no codes; v is the code being refined). initial: the pose regression's estimate.
// iterations: 0 returns it unchanged. poseSubsets: the re-run regression's point subsets
// (estimatePoses).
RefineResult refinePose(PoseNetwork& net, FieldModel& field, const PoseQuery& query, const ObjectPose& initial,
                        int iterations, int poseSubsets, const RefineOptions& options = {});

}  // namespace dtf::nets
