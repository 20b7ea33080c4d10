#include "nets/detector/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace dtf::nets {

cv::Scalar categoryColor(Category c) {
  static const cv::Scalar colors[7] = {{160, 160, 160}, {60, 180, 255}, {255, 120, 40}, {80, 80, 230},
                                       {80, 220, 80},   {230, 80, 200}, {40, 230, 230}};
  return colors[std::clamp(categoryId(c), 0, 6)];
}

cv::Mat drawDetections(const cv::Mat& colorBgr, const std::vector<Detection>& detections) {
  cv::Mat out = colorBgr.clone();
  for (const Detection& d : detections) {
    if (d.mask.empty() || d.mask.size() != out.size()) continue;
    cv::Mat tint(out.size(), CV_8UC3, categoryColor(d.category)), blended;
    cv::addWeighted(out, 0.5, tint, 0.5, 0, blended);
    blended.copyTo(out, d.mask);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(d.mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::drawContours(out, contours, -1, categoryColor(d.category), 2, cv::LINE_AA);
  }
  for (const Detection& d : detections) {
    const cv::Point c(static_cast<int>(std::lround(d.centerPx.x)), static_cast<int>(std::lround(d.centerPx.y)));
    cv::circle(out, c, 7, cv::Scalar(0, 0, 0), 4, cv::LINE_AA);
    cv::circle(out, c, 7, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
    char label[64];
    std::snprintf(label, sizeof label, "%s %.2f", categoryName(d.category).c_str(), d.score);
    const cv::Point at(c.x + 10, c.y - 8);
    cv::putText(out, label, at, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 4, cv::LINE_AA);
    cv::putText(out, label, at, cv::FONT_HERSHEY_SIMPLEX, 0.55, categoryColor(d.category), 1, cv::LINE_AA);
  }
  return out;
}

}  // namespace dtf::nets
