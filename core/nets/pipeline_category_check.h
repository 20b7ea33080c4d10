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
// So by default ("auto") it runs where refinement runs; making it cheap (the
// plain evaluator, fewer shapes) is the way to turning it on everywhere.
#pragma once
#include <string>
#include <vector>

#include "core/common/category.h"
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
};

struct CategoryCandidate {
  Category category = Category::Bottle;
  ObjectPose pose;      // the pose network's estimate under this category
  float residual = 0;   // shapeFitResidual under that pose
};

// Whether the check runs, from a command-line mode: "on", "off", or "auto" (on when the pipeline
// refines, where it costs little). Throws InputError naming `option` for any other mode.
bool categoryCheckEnabled(const std::string& mode, int refineIterations, const std::string& option = "--category-check");

// How well the category's shapes explain the points under `pose`: the mean clamped |SDF| at (up
// to 256 of) the canonicalised points, for the best of the template g (v = 0) and the category's
// training codes v. `clamp` for a pose that squeezes or spreads the points implausibly.
float shapeFitResidual(FieldModel& field, Category category, const std::vector<Eigen::Vector3f>& points,
                          const ObjectPose& pose, float clamp);

// The categories the check tries for a detection: the detector's own first, then every other
// with a heatmap probability of at least minHeatmapScore. Just the detector's when there are no
// scores (ground-truth masks).
std::vector<Category> categoriesToTry(Category detected, const std::vector<float>& categoryScores,
                                      const CategoryCheckOptions& options);

// Poses (one batched pass for all hypotheses of all objects) and residuals: result[i][k] is
// object i under tries[i][k]. queries[i] supplies the points; g comes from the field, v is 0 for
// every hypothesis so that none is favoured by a code meant for another category.
std::vector<std::vector<CategoryCandidate>> fitCategoryCandidates(PoseNetwork& pose, FieldModel& field,
                                                                  const std::vector<PoseQuery>& queries,
                                                                  const std::vector<std::vector<Category>>& tries,
                                                                  const CategoryCheckOptions& options);

// Index into candidates of the category to keep: 0 (the detector's) unless another's residual is
// below switchRatio times it.
size_t chooseCategory(const std::vector<CategoryCandidate>& candidates, const CategoryCheckOptions& options);

}  // namespace dtf::nets
