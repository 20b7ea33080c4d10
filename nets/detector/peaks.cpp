#include "nets/detector/peaks.h"

#include <algorithm>

namespace dtf::nets {

std::vector<HeatmapPeak> extractPeaks(const torch::Tensor& heatmap, const PeakOptions& options) {
  torch::NoGradGuard noGrad;
  auto hm = heatmap.detach().to(torch::kCPU, torch::kFloat).contiguous();
  const int64_t c = hm.size(0), h = hm.size(1), w = hm.size(2);
  auto pooled = torch::max_pool2d(hm.unsqueeze(0), {3, 3}, {1, 1}, {1, 1}).squeeze(0);
  // A pixel is a peak when no 8-neighbour is larger (equal neighbours both survive; the distance
  // rule below, if on, keeps one of them).
  auto kept = hm * (hm == pooled).to(torch::kFloat);
  const int64_t k = std::min<int64_t>(options.topK, c * h * w);
  auto [scores, indices] = kept.view({-1}).topk(k);
  auto s = scores.accessor<float, 1>();
  auto idx = indices.accessor<int64_t, 1>();
  std::vector<HeatmapPeak> peaks;
  std::vector<double> radius2;  // per kept peak
  for (int64_t i = 0; i < k; ++i) {
    if (s[i] < options.scoreThreshold || s[i] <= 0) break;  // topk is sorted
    HeatmapPeak p;
    p.score = s[i];
    p.categoryIndex = static_cast<int>(idx[i] / (h * w));
    p.y = static_cast<int>((idx[i] % (h * w)) / w);
    p.x = static_cast<int>(idx[i] % w);
    bool tooClose = false;
    for (size_t j = 0; j < peaks.size() && !tooClose; ++j) {
      const HeatmapPeak& q = peaks[j];
      const double d2 = double(p.x - q.x) * (p.x - q.x) + double(p.y - q.y) * (p.y - q.y);
      tooClose = d2 < radius2[j];
    }
    if (tooClose) continue;
    const double r = std::max(options.minDistance, options.radiusOf ? options.radiusOf(p) : 0.0);
    peaks.push_back(p);
    radius2.push_back(r * r);
  }
  return peaks;
}

}  // namespace dtf::nets
