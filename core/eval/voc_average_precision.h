// VOC all-point average precision, as the NOCS evaluation computes it (REFERENCE.md section 4).
#pragma once
#include <cstddef>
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

}  // namespace dtf
