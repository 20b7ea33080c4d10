// VOC all-point average precision, as the NOCS evaluation computes it (docs/PROTOCOL.md section 5).
#pragma once
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace dtf {

struct ScoredMatch {
  double score;
  bool truePositive;
};

// Sorts by descending score (stable: equal scores keep their order), precision = TP / rank,
// recall = TP / numGroundTruth; pads precision with 0 at both ends and recall with 0 and 1, makes
// precision non-increasing from the right and sums delta-recall x precision where recall changes.
// In 0..1. No predictions (or numGroundTruth 0) gives 0.
double vocAveragePrecision(std::vector<ScoredMatch> matches, size_t numGroundTruth);

// The one rule of every table that averages AP over categories (the detector stage's and the
// pipeline's): a category without ground truth in the evaluated frames has no AP, so it is left
// out of the mean rather than counted as 0. perCategory holds (ground-truth count, AP) pairs.
// No category with ground truth gives nullopt.
std::optional<double> meanOverCategoriesWithTruth(const std::vector<std::pair<size_t, double>>& perCategory);

}  // namespace dtf
