#include "core/detection/mask_assignment.h"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace dtf {
namespace {

// The background's 4-connected regions (the complement of 8-connected foreground components, so
// a region that does not reach the image border is a hole enclosed by exactly one component).
// Returns, per region label, whether it touches the border.
std::vector<bool> labelBackground(const cv::Mat& foreground, cv::Mat& labels) {
  const int n = cv::connectedComponents(foreground == 0, labels, 4, CV_32S);
  std::vector<bool> touches(static_cast<size_t>(n), false);
  for (int x = 0; x < labels.cols; ++x) touches[labels.at<int>(0, x)] = touches[labels.at<int>(labels.rows - 1, x)] = true;
  for (int y = 0; y < labels.rows; ++y) touches[labels.at<int>(y, 0)] = touches[labels.at<int>(y, labels.cols - 1)] = true;
  return touches;
}

// A peak on the background at (x, y): the heatmap saw an object that the foreground mask missed
// there, at least in part. Without a component the peak gets no pixels and the object is lost
// (a can whose middle the mask missed, between its rim and a neighbour). So it joins
// the component that encloses it (it sits in a hole: the mask caught the object's rim) or else the
// nearest component within maxGapPx; 0 when there is neither.
int componentForPeakOffForeground(const cv::Mat& components, const cv::Mat& background,
                                  const std::vector<bool>& touchesBorder, int x, int y, double maxGapPx) {
  if (!touchesBorder[background.at<int>(y, x)]) {
    // Any step away from the peak reaches the enclosing component first.
    for (int xi = x + 1; xi < components.cols; ++xi)
      if (components.at<int>(y, xi) > 0) return components.at<int>(y, xi);
  }
  const int r = static_cast<int>(std::ceil(maxGapPx));
  int best = 0;
  double bestD = std::numeric_limits<double>::infinity();
  for (int yi = std::max(0, y - r); yi <= std::min(components.rows - 1, y + r); ++yi)
    for (int xi = std::max(0, x - r); xi <= std::min(components.cols - 1, x + r); ++xi) {
      const int c = components.at<int>(yi, xi);
      if (c == 0) continue;
      const double d = std::hypot(xi - x, yi - y);
      if (d <= maxGapPx && d < bestD) bestD = d, best = c;
    }
  return best;
}

}  // namespace

cv::Mat assignForegroundToPeaks(const cv::Mat& foreground, const std::vector<cv::Point2d>& peaks, double maxGapPx,
                                const PeakStrength* strength) {
  CV_Assert(foreground.type() == CV_8UC1);
  if (strength) CV_Assert(strength->weak.size() == peaks.size() && strength->category.size() == peaks.size());
  cv::Mat components;
  const int n = cv::connectedComponents(foreground != 0, components, 8, CV_32S);
  // Peaks inside each component (component 0 is the background).
  std::vector<int> componentOf(peaks.size(), 0);
  std::vector<std::vector<int>> peaksOf(n);
  cv::Mat background;  // labels of the background's 4-connected regions, made for the first peak off the foreground
  std::vector<bool> touchesBorder;
  for (size_t k = 0; k < peaks.size(); ++k) {
    const int x = static_cast<int>(std::lround(peaks[k].x)), y = static_cast<int>(std::lround(peaks[k].y));
    if (x < 0 || y < 0 || x >= foreground.cols || y >= foreground.rows) continue;
    int c = components.at<int>(y, x);
    if (c == 0 && n > 1) {
      if (background.empty()) touchesBorder = labelBackground(foreground, background);
      c = componentForPeakOffForeground(components, background, touchesBorder, x, y, maxGapPx);
    }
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

}  // namespace dtf
