#include "app/viewer/frame_images.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/geometry/box_corners.h"
#include "core/geometry/project_points.h"

namespace dtf::viewer {

cv::Mat colorizeDepth(const cv::Mat& depthMm, float minM, float maxM) {
  cv::Mat scaled;
  const double range = std::max(1e-3, static_cast<double>(maxM - minM)) * 1000.0;
  depthMm.convertTo(scaled, CV_8UC1, 255.0 / range, -255.0 * minM * 1000.0 / range);
  cv::Mat colored;
  cv::applyColorMap(scaled, colored, cv::COLORMAP_TURBO);
  colored.setTo(cv::Scalar(0, 0, 0), depthMm == 0);
  return colored;
}

cv::Mat depthLegend(int width, int height) {
  cv::Mat ramp(1, width, CV_8UC1);
  for (int u = 0; u < width; ++u) ramp.at<uint8_t>(0, u) = static_cast<uint8_t>(255 * u / std::max(1, width - 1));
  cv::Mat bar;
  cv::applyColorMap(cv::repeat(ramp, height, 1), bar, cv::COLORMAP_TURBO);
  return bar;
}

cv::Scalar instanceColor(int k) {
  // Golden-ratio hues: neighbouring ids get far-apart colours.
  const float hue = std::fmod(0.13f + 0.618034f * static_cast<float>(k), 1.f) * 180.f;
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 200, 255)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return cv::Scalar(c[0], c[1], c[2]);
}

cv::Mat overlayMasks(const cv::Mat& colorBgr, const cv::Mat& mask, float alpha) {
  cv::Mat out = colorBgr.clone();
  if (mask.empty()) return out;
  for (int v = 0; v < out.rows; ++v)
    for (int u = 0; u < out.cols; ++u) {
      const int id = mask.at<uint8_t>(v, u);
      if (id == 255) continue;
      const cv::Scalar c = instanceColor(id);
      cv::Vec3b& p = out.at<cv::Vec3b>(v, u);
      for (int ch = 0; ch < 3; ++ch) p[ch] = cv::saturate_cast<uint8_t>((1 - alpha) * p[ch] + alpha * c[ch]);
    }
  return out;
}

void drawProjectedBox(cv::Mat& image, const ObjectPose& pose, const CameraIntrinsics& camera,
                      const cv::Scalar& color, int thickness, bool axes) {
  const Eigen::Matrix<double, 3, 8> c = boxCorners(pose);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 8; ++i) points.push_back(c.col(i).cast<float>());
  // Axes from the centre: half the extent along each object axis.
  points.push_back(pose.t.cast<float>());
  for (int a = 0; a < 3; ++a) points.push_back((pose.t + pose.R.col(a) * pose.size[a] / 2).cast<float>());
  const std::vector<Eigen::Vector2f> px = projectPoints(points, camera);
  auto line = [&](int i, int j, const cv::Scalar& col) {
    if (!px[i].allFinite() || !px[j].allFinite()) return;
    cv::line(image, cv::Point2f(px[i].x(), px[i].y()), cv::Point2f(px[j].x(), px[j].y()), col, thickness, cv::LINE_AA);
  };
  for (const auto& [i, j] : boxCornerEdges()) line(i, j, color);
  if (axes) {
    line(8, 9, cv::Scalar(60, 60, 230));
    line(8, 10, cv::Scalar(60, 200, 60));
    line(8, 11, cv::Scalar(240, 120, 60));
  }
}

}  // namespace dtf::viewer
