#include "nets/detector/targets.h"

#include <algorithm>
#include <cmath>

namespace dtf::nets {

double gaussianRadius(double h, double w, double o) {
  // The three quadratic cases of CenterNet (both corners inside, both outside, one of each).
  double b1 = h + w, c1 = w * h * (1 - o) / (1 + o);
  double r1 = (b1 + std::sqrt(std::max(0.0, b1 * b1 - 4 * c1))) / 2;
  double b2 = 2 * (h + w), c2 = (1 - o) * w * h;
  double r2 = (b2 + std::sqrt(std::max(0.0, b2 * b2 - 16 * c2))) / 2;
  double a3 = 4 * o, b3 = -2 * o * (h + w), c3 = (o - 1) * w * h;
  double r3 = (b3 + std::sqrt(std::max(0.0, b3 * b3 - 4 * a3 * c3))) / 2;
  return std::max(0.0, std::min({r1, r2, r3}));
}

DetectorTargets makeDetectorTargets(const std::vector<DetectorInstance>& instances, int width, int height,
                                    int codeSize, double minOverlap) {
  DetectorTargets t;
  t.heatmap = torch::zeros({6, height, width});
  t.codes = torch::zeros({codeSize, height, width});
  t.codeWeight = torch::zeros({1, height, width});
  auto heat = t.heatmap.accessor<float, 3>();
  auto codes = t.codes.accessor<float, 3>();
  auto weight = t.codeWeight.accessor<float, 3>();
  for (const DetectorInstance& inst : instances) {
    const int cx = static_cast<int>(std::lround(inst.center.x)), cy = static_cast<int>(std::lround(inst.center.y));
    if (cx < 0 || cy < 0 || cx >= width || cy >= height) continue;
    const int radius = static_cast<int>(gaussianRadius(inst.boxHeight, inst.boxWidth, minOverlap));
    const double sigma = (2 * radius + 1) / 6.0;
    const bool hasCode = static_cast<int>(inst.code.size()) == codeSize;
    for (int y = std::max(0, cy - radius); y <= std::min(height - 1, cy + radius); ++y)
      for (int x = std::max(0, cx - radius); x <= std::min(width - 1, cx + radius); ++x) {
        const double d2 = double(x - cx) * (x - cx) + double(y - cy) * (y - cy);
        const float g = static_cast<float>(std::exp(-d2 / (2 * sigma * sigma)));
        float& h = heat[inst.categoryIndex][y][x];
        h = std::max(h, g);
        // The code map follows whichever object's Gaussian is strongest here (any category).
        if (hasCode && g > weight[0][y][x]) {
          weight[0][y][x] = g;
          for (int c = 0; c < codeSize; ++c) codes[c][y][x] = inst.code[c];
        }
      }
    heat[inst.categoryIndex][cy][cx] = 1.0f;
  }
  return t;
}

}  // namespace dtf::nets
