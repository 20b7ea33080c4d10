// Object centres from the keypoint heatmap (paper Section 3.1): local maxima over the
// 8-neighbourhood (a 3x3 max-pool equality), the top K over all categories, a score threshold,
// and optionally a minimum distance between kept peaks (CenterSnap's 10 px) so that one object
// seen as two neighbouring maxima, or as two categories, yields one peak.
#pragma once
#include <torch/torch.h>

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
};

// heatmap: [C, h, w] probabilities (after the sigmoid), any device. Peaks in descending score.
std::vector<HeatmapPeak> extractPeaks(const torch::Tensor& heatmap, const PeakOptions& options);

}  // namespace dtf::nets
