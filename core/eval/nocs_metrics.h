// The NOCS evaluation protocol end to end (docs/PROTOCOL.md sections 3-5): per-frame, per-category
// matching at each threshold, VOC all-point AP per category, mAP over the categories that have
// ground truth. What `dtf metrics` computes.
#pragma once
#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/eval/eval_object.h"
#include "core/geometry/box_iou.h"

namespace dtf {

// The reported metrics, in output order: IoU 25/50/75 %, then degrees/cm pairs.
struct MetricDefinition {
  const char* key;     // "iou25", ..., "5deg2cm", ...
  double iou;          // IoU threshold (0..1), or 0 for a pose metric
  double maxDegrees;   // pose metrics
  double maxCm;
  bool isIou() const { return iou > 0; }
};
constexpr int kNumMetrics = 8;
const std::array<MetricDefinition, kNumMetrics>& metricDefinitions();
// The IoU at which predictions and truths are paired before the pose metrics are matched.
constexpr double kPosePrematchIou = 0.1;

struct CategoryMetrics {
  std::array<double, kNumMetrics> ap{};  // percent
  int numTruths = 0;
  int numPredictions = 0;
};

struct NocsMetrics {
  IouMode iouMode = IouMode::Exact;
  std::array<double, kNumMetrics> mAP{};                // percent, mean over perCategory
  std::map<Category, CategoryMetrics> perCategory;      // only categories with ground truth
  int predictionFramesWithoutTruth = 0;                 // their predictions count as false positives
};

// truths, predictions: the two files' frames, paired by frame id (a truth frame absent from the
// predictions has none). Symmetry: isAxisSymmetric(category, truth's handleVisible) for both IoU
// (prediction rotated about its y axis, best of 20) and rotation error (y axes only). For the pose
// metrics only the pairs matched at IoU 0.1 take part, and their truths are the AP's ground-truth
// count (as in the NOCS code).
NocsMetrics evaluateNocs(const std::vector<EvalFrame>& truths, const std::vector<EvalFrame>& predictions, IouMode mode);

}  // namespace dtf
