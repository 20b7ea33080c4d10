// The picture of the paper's Figure 3: predicted boxes (red) and true boxes (green) projected
// onto the colour image, with the predicted category beside each box.
#pragma once
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry/camera_intrinsics.h"
#include "core/io/gt_object.h"
#include "nets/pipeline/estimator.h"

namespace dtf::nets {

// colorBgr CV_8UC3; returns a copy with the boxes drawn (edges behind the camera are skipped).
cv::Mat drawPoseBoxes(const cv::Mat& colorBgr, const CameraIntrinsics& camera, const std::vector<PipelineObject>& predicted,
                      const std::vector<GtObject>& truth);

}  // namespace dtf::nets
