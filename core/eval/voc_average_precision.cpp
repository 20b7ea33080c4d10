#include "core/eval/voc_average_precision.h"

#include <algorithm>

namespace dtf {

double vocAveragePrecision(std::vector<ScoredMatch> matches, size_t numGroundTruth) {
  if (matches.empty() || numGroundTruth == 0) return 0;
  std::stable_sort(matches.begin(), matches.end(),
                   [](const ScoredMatch& a, const ScoredMatch& b) { return a.score > b.score; });
  const size_t n = matches.size();
  std::vector<double> precision(n + 2, 0.0), recall(n + 2, 0.0);
  size_t tp = 0;
  for (size_t i = 0; i < n; ++i) {
    tp += matches[i].truePositive ? 1 : 0;
    precision[i + 1] = static_cast<double>(tp) / static_cast<double>(i + 1);
    recall[i + 1] = static_cast<double>(tp) / static_cast<double>(numGroundTruth);
  }
  recall[n + 1] = 1;
  for (size_t i = n + 1; i-- > 0;) precision[i] = std::max(precision[i], precision[i + 1]);
  double ap = 0;
  for (size_t i = 1; i < n + 2; ++i)
    if (recall[i] != recall[i - 1]) ap += (recall[i] - recall[i - 1]) * precision[i];
  return ap;
}

std::optional<double> meanOverCategoriesWithTruth(const std::vector<std::pair<size_t, double>>& perCategory) {
  double sum = 0;
  size_t counted = 0;
  for (const auto& [numTruth, ap] : perCategory)
    if (numTruth > 0) sum += ap, ++counted;
  if (counted == 0) return std::nullopt;
  return sum / static_cast<double>(counted);
}

}  // namespace dtf
