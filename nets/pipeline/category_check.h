// A second opinion on the detector's category. The detector names an object by its heatmap peak,
// and with a receptive field smaller than most objects it confuses look-alikes (a can read as a
// bottle, a laptop's lid as a camera; docs/HISTORY.md). The points under the mask hold what the
// image patch does not: the object's whole metric shape. So for each category the heatmap also
// found plausible at the peak, the pose network places that category on the points, and the SDF
// of the best of the category's shapes (its template and its training instances) at the points,
// in that canonical frame, says how well it fits. A category that fits clearly better than the
// detector's replaces it.
// Only detections with another plausible category are checked (their own category keeps the pose
// stage's pose), and the residual runs on the libtorch-free evaluator with a shortlist of shapes
// (core/field/category_shape_set.h). It raises IoU50 but costs about three times the pose stage
// (docs/HISTORY.md), so "auto" leaves it to refinement.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/common/category.h"
#include "core/field/category_shape_set.h"
#include "core/geometry/object_pose.h"
#include "nets/field/model.h"
#include "nets/pose/inference.h"
#include "nets/pose/network.h"

namespace dtf::nets {

struct CategoryCheckOptions {
  bool enabled = false;
  // Categories whose heatmap probability at the peak is below this are not tried (most objects
  // have none above it but their own, so the check usually costs nothing).
  float minHeatmapScore = 0.02f;
  // Switch when the best other category's fit residual is below this fraction of the detector's
  // category's: the detector is right most of the time, so the other must be clearly better.
  float switchRatio = 0.6f;
  // |SDF| is clamped here (canonical units, diagonal 1) so that a few stray points from a mask's
  // bleed do not decide.
  float residualClamp = 0.05f;
  // The categories' shapes for the residual; built from the field when null. Callers that run
  // many frames build it once (categoryShapeSet), since each category's 21 evaluators take ~8 MB.
  std::shared_ptr<const field::CategoryShapeSet> shapes;
};

struct CategoryCandidate {
  Category category = Category::Bottle;
  ObjectPose pose;      // the pose network's estimate under this category
  float residual = 0;   // shapeFitResidual under that pose
};

// The field's category shapes for shapeFitResidual (its weights exported to the plain evaluator).
std::shared_ptr<const field::CategoryShapeSet> categoryShapeSet(FieldModel& field);

// How well the category's shapes explain the points under `pose`: the mean clamped |SDF| at (up
// to 128 of) the canonicalised points, for the best of the template g (v = 0) and the category's
// training codes v. `clamp` for a pose that squeezes or spreads the points implausibly.
float shapeFitResidual(const field::CategoryShapeSet& shapes, Category category, const std::vector<Eigen::Vector3f>& points,
                       const ObjectPose& pose, float clamp);

// The categories the check tries for a detection: the detector's own first, then every other
// with a heatmap probability of at least minHeatmapScore. Just the detector's when there are no
// scores (ground-truth masks).
std::vector<Category> categoriesToTry(Category detected, const std::vector<float>& categoryScores,
                                      const CategoryCheckOptions& options);

// The candidates of each object: result[i][k] is object i under tries[i][k]. The first is the
// detector's category under detectedPoses[i] (the pose stage's estimate with the detector's v);
// every other category is placed by the pose network (one batched pass for all of the frame's)
// with v = 0, since the detector's v was read for another category. Only objects with something
// to compare are scored; an object with a single category keeps residual 0.
std::vector<std::vector<CategoryCandidate>> fitCategoryCandidates(PoseNetwork& pose, FieldModel& field,
                                                                  const std::vector<PoseQuery>& queries,
                                                                  const std::vector<ObjectPose>& detectedPoses,
                                                                  const std::vector<std::vector<Category>>& tries,
                                                                  const CategoryCheckOptions& options);

// Index into candidates of the category to keep: 0 (the detector's) unless another's residual is
// below switchRatio times it.
size_t chooseCategory(const std::vector<CategoryCandidate>& candidates, const CategoryCheckOptions& options);

}  // namespace dtf::nets
