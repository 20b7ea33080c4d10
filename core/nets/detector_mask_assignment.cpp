#include "core/nets/detector_mask_assignment.h"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace dtf::nets {

cv::Mat assignForegroundToPeaks(const cv::Mat& foreground, const std::vector<cv::Point2d>& peaks, double maxGapPx,
                                const PeakStrength* strength) {
  CV_Assert(foreground.type() == CV_8UC1);
  if (strength) CV_Assert(strength->weak.size() == peaks.size() && strength->category.size() == peaks.size());
  cv::Mat components;
  const int n = cv::connectedComponents(foreground != 0, components, 8, CV_32S);
  // Peaks inside each component (component 0 is the background).
  std::vector<int> componentOf(peaks.size(), 0);
  std::vector<std::vector<int>> peaksOf(n);
  for (size_t k = 0; k < peaks.size(); ++k) {
    const int x = static_cast<int>(std::lround(peaks[k].x)), y = static_cast<int>(std::lround(peaks[k].y));
    if (x < 0 || y < 0 || x >= foreground.cols || y >= foreground.rows) continue;
    const int c = components.at<int>(y, x);
    componentOf[k] = c;
    if (c > 0) peaksOf[c].push_back(static_cast<int>(k));
  }
  // A component without a peak: the nearest peak over its pixels, if within maxGapPx.
  std::vector<int> adopted(n, -1);
  std::vector<double> bestGap(n, std::numeric_limits<double>::infinity());
  if (!peaks.empty()) {
    for (int y = 0; y < components.rows; ++y)
      for (int x = 0; x < components.cols; ++x) {
        const int c = components.at<int>(y, x);
        if (c == 0 || !peaksOf[c].empty()) continue;
        for (size_t k = 0; k < peaks.size(); ++k) {
          const double d = std::hypot(x - peaks[k].x, y - peaks[k].y);
          if (d < bestGap[c]) bestGap[c] = d, adopted[c] = static_cast<int>(k);
        }
      }
    for (int c = 1; c < n; ++c)
      if (bestGap[c] > maxGapPx) adopted[c] = -1;
  }
  // A weak second maximum on a strong peak's object hands what it won to that peak.
  std::vector<int> owner(peaks.size());
  for (size_t k = 0; k < peaks.size(); ++k) {
    owner[k] = static_cast<int>(k);
    if (!strength || !strength->weak[k] || componentOf[k] == 0) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (int j : peaksOf[componentOf[k]]) {
      if (strength->weak[j] || strength->category[j] != strength->category[k]) continue;
      const double d = std::hypot(peaks[j].x - peaks[k].x, peaks[j].y - peaks[k].y);
      if (d < nearest) nearest = d, owner[k] = j;
    }
  }
  cv::Mat labels(foreground.size(), CV_32SC1, cv::Scalar(-1));
  for (int y = 0; y < components.rows; ++y)
    for (int x = 0; x < components.cols; ++x) {
      const int c = components.at<int>(y, x);
      if (c == 0) continue;
      if (peaksOf[c].empty()) {
        labels.at<int>(y, x) = adopted[c] < 0 ? -1 : owner[adopted[c]];
        continue;
      }
      int best = -1;
      double bestD2 = std::numeric_limits<double>::infinity();
      for (int k : peaksOf[c]) {
        const double d2 = (x - peaks[k].x) * (x - peaks[k].x) + (y - peaks[k].y) * (y - peaks[k].y);
        if (d2 < bestD2) bestD2 = d2, best = k;
      }
      labels.at<int>(y, x) = owner[best];
    }
  return labels;
}

}  // namespace dtf::nets
