// How the detector's one foreground mask S becomes one mask per peak. Rule:
//   1. split the foreground into 8-connected components;
//   2. a component that contains peaks is divided among them by nearest peak (image distance),
//      so touching objects split along the bisector of their centres;
//   3. a component with no peak joins the nearest peak when it comes within maxGapPx of it
//      (a peak that landed just off its object, or an object cut in two by an occluder), and is
//      dropped otherwise (foreground with no detected object).
// A peak on the background takes part in step 2 for the component that encloses it (it lies in
// a hole of it) or else the nearest component within maxGapPx: the heatmap found an object whose
// middle the foreground missed, and without a share it would get no pixels at all.
// Pixels of no peak are -1.
//
// With weak peaks (below the detector's score threshold, DetectorConfig::weakScoreThreshold):
// a weak peak that shares its component with a strong peak of its own category is taken for a
// second maximum on that object. Its pixels go to the nearest such strong peak, and it gets
// none. Other weak peaks take part in the split like any peak; they also cut a strong peak's
// mask away from a neighbour of another category that it would otherwise have swallowed.
#pragma once
#include <opencv2/core.hpp>
#include <vector>

namespace dtf {

struct PeakStrength {
  std::vector<bool> weak;     // one per peak
  std::vector<int> category;  // one per peak, any labels that compare equal within a category
};

// foreground: CV_8UC1, non-zero = object. peaks: pixel positions in the same image.
// Returns CV_32SC1 labels: index into peaks, or -1.
cv::Mat assignForegroundToPeaks(const cv::Mat& foreground, const std::vector<cv::Point2d>& peaks, double maxGapPx,
                                const PeakStrength* strength = nullptr);

}  // namespace dtf
