// The alignment step of the iterative refinement (paper 4.2, "IR"): move the reconstructed shape
// onto the observed points through the field's SDF. A similarity update (rotation
// R0 exp([w]x), translation t0 + dt, scale s0 exp(ds); the scale only with optimiseScale) takes
// the observed points to the canonical frame, x = (R0 exp([w]x))^T (p - t0 - dt) / (s0 exp(ds));
// a few Adam steps drive the SDF there to 0, optionally updating the deformation code v with it
// (regularised towards where it started).
// The residual is clamped so points that do not belong to the object (mask leaks) stop pulling.
#pragma once
#include <torch/torch.h>

#include <Eigen/Core>
#include <vector>

#include "core/common/category.h"
#include "core/geometry/object_pose.h"
#include "nets/field/model.h"

namespace dtf::nets {

struct SdfAlignmentOptions {
  int steps = 30;
  double learningRate = 0.01;   // rotation (rad), translation and log-scale in canonical units
  bool optimiseCode = true;
  // Off: the regression's size stays and only R, t and v move, since a partial view's SDF fit
  // shrinks or stretches boxes the regression sized right (validation: docs/HISTORY.md).
  bool optimiseScale = false;
  double codeLearningRate = 0.005;
  double codeRegularisation = 1e-2;  // weight of |v - v0|^2
  double residualClamp = 0.05;       // canonical units; |SDF| beyond it gives no gradient
  // The observed points each step fits (random subset). 256 halves the refinement's time but lost
  // accuracy on the test split (docs/HISTORY.md); `dtf eval --refine-points` trades the two.
  int maxPoints = 512;
};

struct SdfAlignmentResult {
  ObjectPose pose;
  std::vector<float> deformCode;
  double initialLoss = 0, finalLoss = 0;  // mean clamped |SDF| (canonical units)
};

// Mean clamped |SDF| of the points under a pose and code: how well the shape fits the points.
// residuals (optional): |SDF| of every point, canonical units.
double fieldFitLoss(FieldModel& field, Category category, const std::vector<float>& deformCode,
                    const std::vector<Eigen::Vector3f>& points, const ObjectPose& pose, double residualClamp,
                    std::vector<float>* residuals = nullptr);

SdfAlignmentResult alignToField(FieldModel& field, Category category, const std::vector<float>& deformCode,
                                const std::vector<Eigen::Vector3f>& points, const ObjectPose& start,
                                const SdfAlignmentOptions& options = {});

}  // namespace dtf::nets
