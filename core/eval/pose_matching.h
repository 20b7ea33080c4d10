// Matching by pose error for the degree/centimetre metrics (the common NOCS protocol): applied to
// the predictions and truths that were matched at IoU 0.1.
#pragma once
#include <Eigen/Core>

#include "core/eval/iou_matching.h"

namespace dtf {

// degrees, centimetres: #predictions x #truths errors, predictions in descending score order.
// For each prediction, the truths are walked by ascending (degrees + cm) (stable for ties) and
// the first unmatched one with degrees <= maxDegrees and cm <= maxCm is taken.
Matching matchByPose(const Eigen::MatrixXd& degrees, const Eigen::MatrixXd& centimetres, double maxDegrees,
                     double maxCm);

}  // namespace dtf
