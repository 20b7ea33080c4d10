#include "core/eval/nocs_metrics.h"

#include <algorithm>
#include <numeric>
#include <unordered_map>

#include "core/eval/iou_matching.h"
#include "core/eval/pose_matching.h"
#include "core/eval/voc_average_precision.h"
#include "core/geometry/pose_error.h"
#include "core/geometry/symmetric_box_iou.h"

namespace dtf {

const std::array<MetricDefinition, kNumMetrics>& metricDefinitions() {
  static const std::array<MetricDefinition, kNumMetrics> defs = {{
      {"iou25", 0.25, 0, 0},
      {"iou50", 0.50, 0, 0},
      {"iou75", 0.75, 0, 0},
      {"5deg2cm", 0, 5, 2},
      {"5deg5cm", 0, 5, 5},
      {"10deg2cm", 0, 10, 2},
      {"10deg5cm", 0, 10, 5},
      {"10deg10cm", 0, 10, 10},
  }};
  return defs;
}

namespace {

// Everything the AP of one category at one metric needs, gathered over all frames.
struct Accumulator {
  std::vector<ScoredMatch> matches;
  size_t numTruths = 0;
};

void evaluateFrameCategory(const std::vector<const EvalObject*>& truths, std::vector<const EvalObject*> preds,
                           IouMode mode, std::array<Accumulator, kNumMetrics>& acc) {
  std::stable_sort(preds.begin(), preds.end(), [](const EvalObject* a, const EvalObject* b) { return a->score > b->score; });
  const int np = static_cast<int>(preds.size()), ng = static_cast<int>(truths.size());
  Eigen::MatrixXd iou(np, ng);
  for (int p = 0; p < np; ++p)
    for (int g = 0; g < ng; ++g)
      iou(p, g) = symmetricBoxIou3d(preds[p]->pose, truths[g]->pose,
                                    isAxisSymmetric(truths[g]->category, truths[g]->handleVisible), mode);

  const Matching pre = matchByIou(iou, kPosePrematchIou);
  std::vector<int> keptPreds, keptTruths;
  for (int p = 0; p < np; ++p)
    if (pre.predictionToTruth[p] >= 0) keptPreds.push_back(p);
  for (int g = 0; g < ng; ++g)
    if (pre.truthToPrediction[g] >= 0) keptTruths.push_back(g);
  Eigen::MatrixXd degrees(keptPreds.size(), keptTruths.size()), cm(keptPreds.size(), keptTruths.size());
  for (size_t a = 0; a < keptPreds.size(); ++a)
    for (size_t b = 0; b < keptTruths.size(); ++b) {
      const EvalObject& p = *preds[keptPreds[a]];
      const EvalObject& g = *truths[keptTruths[b]];
      degrees(a, b) = rotationErrorDeg(p.pose.R, g.pose.R, isAxisSymmetric(g.category, g.handleVisible));
      cm(a, b) = translationErrorCm(p.pose.t, g.pose.t);
    }

  const auto& defs = metricDefinitions();
  for (int m = 0; m < kNumMetrics; ++m) {
    if (defs[m].isIou()) {
      const Matching match = matchByIou(iou, defs[m].iou);
      for (int p = 0; p < np; ++p) acc[m].matches.push_back({preds[p]->score, match.predictionToTruth[p] >= 0});
      acc[m].numTruths += ng;
    } else {
      const Matching match = matchByPose(degrees, cm, defs[m].maxDegrees, defs[m].maxCm);
      for (size_t a = 0; a < keptPreds.size(); ++a)
        acc[m].matches.push_back({preds[keptPreds[a]]->score, match.predictionToTruth[a] >= 0});
      acc[m].numTruths += keptTruths.size();
    }
  }
}

}  // namespace

NocsMetrics evaluateNocs(const std::vector<EvalFrame>& truths, const std::vector<EvalFrame>& predictions, IouMode mode) {
  NocsMetrics out;
  out.iouMode = mode;
  std::unordered_map<std::string, const EvalFrame*> predByFrame;
  for (const auto& f : predictions) predByFrame[f.id] = &f;
  std::unordered_map<std::string, const EvalFrame*> truthByFrame;
  for (const auto& f : truths) truthByFrame[f.id] = &f;

  std::array<std::array<Accumulator, kNumMetrics>, kNumCategories> acc;
  std::array<int, kNumCategories> numTruths{}, numPreds{};
  auto evaluateFrame = [&](const EvalFrame* truthFrame, const EvalFrame* predFrame) {
    for (Category c : kCategories) {
      std::vector<const EvalObject*> t, p;
      if (truthFrame)
        for (const auto& o : truthFrame->objects)
          if (o.category == c) t.push_back(&o);
      if (predFrame)
        for (const auto& o : predFrame->objects)
          if (o.category == c) p.push_back(&o);
      numTruths[categoryIndex(c)] += static_cast<int>(t.size());
      numPreds[categoryIndex(c)] += static_cast<int>(p.size());
      if (!t.empty() || !p.empty()) evaluateFrameCategory(t, p, mode, acc[categoryIndex(c)]);
    }
  };
  for (const auto& f : truths) {
    auto it = predByFrame.find(f.id);
    evaluateFrame(&f, it == predByFrame.end() ? nullptr : it->second);
  }
  for (const auto& f : predictions)
    if (!truthByFrame.count(f.id)) {
      ++out.predictionFramesWithoutTruth;
      evaluateFrame(nullptr, &f);
    }

  for (Category c : kCategories) {
    const int ci = categoryIndex(c);
    if (numTruths[ci] == 0) continue;  // left out of the mean and of the per-category table
    CategoryMetrics cm;
    cm.numTruths = numTruths[ci];
    cm.numPredictions = numPreds[ci];
    for (int m = 0; m < kNumMetrics; ++m) cm.ap[m] = 100.0 * vocAveragePrecision(acc[ci][m].matches, acc[ci][m].numTruths);
    out.perCategory[c] = cm;
  }
  for (int m = 0; m < kNumMetrics; ++m) {
    std::vector<std::pair<size_t, double>> apByCategory;
    for (const auto& [c, cm] : out.perCategory) apByCategory.emplace_back(cm.numTruths, cm.ap[m]);
    out.mAP[m] = meanOverCategoriesWithTruth(apByCategory).value_or(0);
  }
  return out;
}

}  // namespace dtf
