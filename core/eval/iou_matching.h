// Greedy matching of one frame's predictions to its ground truths of one category by 3D IoU, the
// NOCS way (docs/PROTOCOL.md section 5).
#pragma once
#include <Eigen/Core>
#include <vector>

namespace dtf {

struct Matching {
  std::vector<int> predictionToTruth;  // truth index or -1, per prediction
  std::vector<int> truthToPrediction;  // prediction index or -1, per truth
};

// iou: #predictions x #truths, predictions already in descending score order. For each
// prediction in turn, the truths are walked in descending IoU (stable for ties): already matched
// ones are skipped, the walk stops at the first IoU < threshold, and a truth is taken when
// IoU > threshold (strictly: IoU == threshold neither matches nor stops the walk, as in NOCS).
// Categories are not compared here: the caller matches per category.
Matching matchByIou(const Eigen::MatrixXd& iou, double threshold);

}  // namespace dtf
