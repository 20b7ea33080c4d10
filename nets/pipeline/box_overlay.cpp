#include "nets/pipeline/box_overlay.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/geometry/box_corners.h"

namespace dtf::nets {

namespace {
void drawBox(cv::Mat& img, const CameraIntrinsics& camera, const ObjectPose& pose, const cv::Scalar& color, int width) {
  const Eigen::Matrix<double, 3, 8> c = boxCorners(pose);
  std::vector<cv::Point2d> px(8);
  std::vector<bool> ok(8);
  for (int i = 0; i < 8; ++i) {
    ok[i] = c(2, i) > 1e-3;
    if (ok[i]) {
      Eigen::Vector2d p = camera.project(c.col(i));
      px[i] = cv::Point2d(p.x(), p.y());
    }
  }
  for (const auto& [i, j] : boxCornerEdges())
    if (ok[i] && ok[j]) cv::line(img, px[i], px[j], color, width, cv::LINE_AA);
}
}  // namespace

cv::Mat drawPoseBoxes(const cv::Mat& colorBgr, const CameraIntrinsics& camera, const std::vector<PipelineObject>& predicted,
                      const std::vector<GtObject>& truth) {
  cv::Mat img = colorBgr.clone();
  for (const GtObject& g : truth)
    if (g.category != Category::Distractor) drawBox(img, camera, g.pose, cv::Scalar(0, 200, 0), 2);
  for (const PipelineObject& o : predicted) {
    drawBox(img, camera, o.pose, cv::Scalar(0, 0, 255), 2);
    Eigen::Vector2d p = camera.project(o.pose.t);
    cv::putText(img, categoryName(o.category), cv::Point2d(p.x() + 4, p.y() - 4), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 0, 255), 1, cv::LINE_AA);
  }
  return img;
}

}  // namespace dtf::nets
