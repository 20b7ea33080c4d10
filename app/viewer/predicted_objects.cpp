#include "app/viewer/predicted_objects.h"

#include <algorithm>
#include <numeric>

#include "core/geometry/pose_error.h"
#include "core/geometry/symmetric_box_iou.h"

namespace dtf::viewer {

void matchToGroundTruth(std::vector<PredictedObject>& predictions, const std::vector<SceneObject>& groundTruth) {
  std::vector<size_t> order(predictions.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return predictions[a].score > predictions[b].score; });
  std::vector<bool> taken(groundTruth.size(), false);
  for (size_t k : order) {
    PredictedObject& p = predictions[k];
    p.groundTruth = -1;
    p.iou = p.rotationErrorDeg = p.translationErrorCm = 0;
    double best = 0;
    for (size_t g = 0; g < groundTruth.size(); ++g) {
      if (taken[g] || groundTruth[g].category != p.category) continue;
      const double iou = symmetricBoxIou3d(p.pose, groundTruth[g].pose, isAxisSymmetric(p.category), IouMode::Exact);
      if (iou > best) {
        best = iou;
        p.groundTruth = static_cast<int>(g);
      }
    }
    if (p.groundTruth < 0) continue;
    taken[static_cast<size_t>(p.groundTruth)] = true;
    const ObjectPose& truth = groundTruth[static_cast<size_t>(p.groundTruth)].pose;
    p.iou = best;
    p.rotationErrorDeg = rotationErrorDeg(p.pose.R, truth.R, isAxisSymmetric(p.category));
    p.translationErrorCm = translationErrorCm(p.pose.t, truth.t);
  }
}

}  // namespace dtf::viewer
