#include "core/eval/pose_matching.h"

#include <algorithm>
#include <numeric>

namespace dtf {

Matching matchByPose(const Eigen::MatrixXd& degrees, const Eigen::MatrixXd& centimetres, double maxDegrees,
                     double maxCm) {
  const int numPred = static_cast<int>(degrees.rows()), numTruth = static_cast<int>(degrees.cols());
  Matching m{std::vector<int>(numPred, -1), std::vector<int>(numTruth, -1)};
  std::vector<int> order(numTruth);
  for (int p = 0; p < numPred; ++p) {
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return degrees(p, a) + centimetres(p, a) < degrees(p, b) + centimetres(p, b);
    });
    for (int g : order) {
      if (m.truthToPrediction[g] >= 0) continue;
      if (degrees(p, g) > maxDegrees || centimetres(p, g) > maxCm) continue;
      m.truthToPrediction[g] = p;
      m.predictionToTruth[p] = g;
      break;
    }
  }
  return m;
}

}  // namespace dtf
