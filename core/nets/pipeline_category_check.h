// A second opinion on the detector's category. The detector names an object by its heatmap peak,
// and with a receptive field smaller than most objects it confuses look-alikes (a can read as a
// bottle, a laptop's lid as a camera): in session 6, 63 of 300 test objects had a peak on them
// of the wrong category. The points under the mask hold what the image patch does not: the
// object's whole metric shape. So for each category the heatmap also found plausible at the
// peak, the pose network places that category on the points, and the SDF of the best of the
// category's shapes (its template and its training instances) at the points, in that canonical
// frame, says how well it fits. A category that fits clearly better than the detector's replaces it.
//
// Measured (session 8, `dtf eval --stage pipeline --category-check on|off`, clean test split, one
// thread; exact IoU, NOCS-code IoU50 in brackets):
//   80 frames, no refinement: IoU50 42.3 -> 44.7 (58.9 -> 64.3), 5°5cm 60.1 -> 59.6,
//     10°5cm 78.7 -> 77.8, for about 360 ms a frame (each hypothesis runs its category's 21
//     shapes over 256 points through the field): more than the rest of the frame together;
//   40 frames, 2 refinement iterations: IoU50 47.7 -> 51.5 (61.5 -> 68.3), 5°5cm 73.4 -> 73.1,
//     10°5cm 82.4 -> 82.8, for 8% of the refined frame's time.
// Session 9 made it about 5x cheaper: only detections with another plausible category are
// checked (their own category keeps the pose stage's pose), and the residual runs on the
// libtorch-free evaluator with a shortlist of shapes (core/field/category_shape_set.h), spread over
// the pipeline's threads. Same test split and machine, one thread: 62 ms a frame (330 for session
// 8's code on its first 20 frames), IoU50 44.7 (64.1), 5°5cm 59.0, 10°5cm 78.6. That is still three
// times the pose stage's 19 ms in the same run, so "auto" still leaves it to refinement.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/common/category.h"
#include "core/field/category_shape_set.h"
#include "core/geometry/object_pose.h"
#include "core/nets/field_model.h"
#include "core/nets/pose_inference.h"
#include "core/nets/pose_network.h"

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

// Whether the check runs, from a command-line mode: "on", "off", or "auto": on when the pipeline
// refines (where it costs little) and the point classifier (pipeline_point_category.h) is off.
// With the classifier on, the check renamed more objects away from their true category than
// towards it (session 13, validation, 2 refinement iterations: IoU50 57.0 -> 55.6 clean, 51.9 ->
// 48.7 real style). Throws InputError naming `option` for any other mode.
bool categoryCheckEnabled(const std::string& mode, int refineIterations, bool pointClassifier,
                          const std::string& option = "--category-check");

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
