// A picture of what the detector found: each object's mask tinted in its category's colour with
// its outline, the peak as a ring, and "category score" beside it.
#pragma once
#include <opencv2/core.hpp>
#include <vector>

#include "nets/detector/model.h"

namespace dtf::nets {

// colorBgr: the frame (CV_8UC3, the size the detections refer to). Returns a new image.
cv::Mat drawDetections(const cv::Mat& colorBgr, const std::vector<Detection>& detections);

// One fixed BGR colour per category.
cv::Scalar categoryColor(Category c);

}  // namespace dtf::nets
