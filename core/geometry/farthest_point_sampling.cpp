#include "core/geometry/farthest_point_sampling.h"

#include <algorithm>
#include <limits>
#include <random>

namespace dtf {

std::vector<int> farthestPointSampling(const std::vector<Eigen::Vector3f>& points, int count, uint32_t seed) {
  const int n = static_cast<int>(points.size());
  count = std::min(std::max(count, 0), n);
  std::vector<int> chosen;
  if (count == 0) return chosen;
  chosen.reserve(count);
  std::mt19937 rng(seed);
  int current = std::uniform_int_distribution<int>(0, n - 1)(rng);
  std::vector<float> distanceSq(n, std::numeric_limits<float>::infinity());
  for (int k = 0; k < count; ++k) {
    chosen.push_back(current);
    int next = 0;
    float farthest = -1;
    for (int i = 0; i < n; ++i) {
      distanceSq[i] = std::min(distanceSq[i], (points[i] - points[current]).squaredNorm());
      if (distanceSq[i] > farthest) {
        farthest = distanceSq[i];
        next = i;
      }
    }
    current = next;
  }
  return chosen;
}

}  // namespace dtf
