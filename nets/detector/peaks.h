// Object centres from the keypoint heatmap (paper Section 3.1): local maxima over the
// 8-neighbourhood (a 3x3 max-pool equality), the top K over all categories, a score threshold,
// and optionally a minimum distance between kept peaks (CenterSnap's 10 px) so that one object
// seen as two neighbouring maxima, or as two categories, yields one peak. The distance may
// depend on the kept peak (radiusOf): an object's image size shrinks with its depth, so a
// radius in metres at the peak's depth suits near and far objects alike.
#pragma once
#include <torch/torch.h>

#include <functional>
#include <vector>

namespace dtf::nets {

struct HeatmapPeak {
  int categoryIndex = 0;  // channel 0..5
  float score = 0;        // heatmap probability
  int x = 0, y = 0;       // output-grid pixel
};

struct PeakOptions {
  int topK = 64;
  double scoreThreshold = 0.3;
  // Minimum distance between kept peaks in output-grid pixels (0: off). Stronger peaks win.
  double minDistance = 0;
  // When set: the suppression radius around each kept peak (output-grid pixels), used where it
  // exceeds minDistance.
  std::function<double(const HeatmapPeak&)> radiusOf;
};

// heatmap: [C, h, w] probabilities (after the sigmoid), any device. Peaks in descending score.
std::vector<HeatmapPeak> extractPeaks(const torch::Tensor& heatmap, const PeakOptions& options);

}  // namespace dtf::nets
