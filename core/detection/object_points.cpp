#include "core/detection/object_points.h"

#include <algorithm>

#include "core/common/error.h"
#include "core/geometry/depth_back_projection.h"
#include "core/io/frame_warnings.h"

namespace dtf {

namespace {
std::string sizeText(const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }
}  // namespace

void checkFrameForPose(const RgbdFrame& frame) {
  const std::string depthFile = frame.prefix + "_depth.png";
  if (frame.depthMm.empty()) throw InputError(depthFile, "no depth image");
  if (frame.depthMm.type() != CV_16UC1) throw InputError(depthFile, "depth must be 16-bit millimetres");
  if (!frame.colorBgr.empty() && frame.colorBgr.size() != frame.depthMm.size())
    throw InputError(frame.prefix + "_color.png", "colour image is " + sizeText(frame.colorBgr) + " but the depth image is " +
                                                      sizeText(frame.depthMm) + "; they must be the same size");
  if (!frame.mask.empty() && frame.mask.size() != frame.depthMm.size())
    throw InputError(frame.prefix + "_mask.png", "mask is " + sizeText(frame.mask) + " but the depth image is " +
                                                     sizeText(frame.depthMm));
  requireDepthReadings(frame);
}

std::vector<Eigen::Vector3f> maskedPoints(const RgbdFrame& frame, const cv::Mat& mask) {
  if (mask.type() != CV_8UC1 || mask.size() != frame.depthMm.size())
    throw InputError(frame.prefix, "object mask is " + sizeText(mask) + ", not an 8-bit mask of the depth's size " +
                                       sizeText(frame.depthMm));
  return backProjectDepth(frame.depthMm, frame.intrinsics, mask);
}

std::vector<Eigen::Vector3f> keepPointsNearMedian(const std::vector<Eigen::Vector3f>& points, float radius, size_t minKept) {
  if (points.empty()) return points;
  Eigen::Vector3f median;
  std::vector<float> values(points.size());
  for (int axis = 0; axis < 3; ++axis) {
    for (size_t i = 0; i < points.size(); ++i) values[i] = points[i][axis];
    std::nth_element(values.begin(), values.begin() + static_cast<long>(values.size() / 2), values.end());
    median[axis] = values[values.size() / 2];
  }
  std::vector<Eigen::Vector3f> kept;
  kept.reserve(points.size());
  for (const Eigen::Vector3f& p : points)
    if ((p - median).norm() <= radius) kept.push_back(p);
  return kept.size() >= minKept ? kept : points;
}

}  // namespace dtf
