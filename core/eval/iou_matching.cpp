#include "core/eval/iou_matching.h"

#include <algorithm>
#include <numeric>

namespace dtf {

Matching matchByIou(const Eigen::MatrixXd& iou, double threshold) {
  const int numPred = static_cast<int>(iou.rows()), numTruth = static_cast<int>(iou.cols());
  Matching m{std::vector<int>(numPred, -1), std::vector<int>(numTruth, -1)};
  std::vector<int> order(numTruth);
  for (int p = 0; p < numPred; ++p) {
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return iou(p, a) > iou(p, b); });
    for (int g : order) {
      if (m.truthToPrediction[g] >= 0) continue;
      if (iou(p, g) < threshold) break;
      if (iou(p, g) > threshold) {
        m.truthToPrediction[g] = p;
        m.predictionToTruth[p] = g;
        break;
      }
    }
  }
  return m;
}

}  // namespace dtf
