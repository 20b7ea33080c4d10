#include "nets/detector/evaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/core.hpp>

#include "core/eval/voc_average_precision.h"
#include "core/io/frame_warnings.h"
#include "core/io/nocs_frame_reader.h"

namespace dtf::nets {

nlohmann::json DetectorEvaluation::toJson() const {
  nlohmann::json j;
  nlohmann::json perCategory = nlohmann::json::object();
  std::vector<std::pair<size_t, double>> apByCategory;
  double iouSum = 0, errSum = 0, normSum = 0;
  int iouCats = 0, codeCats = 0;
  for (int i = 0; i < 6; ++i) {
    const auto& s = categories[i];
    nlohmann::json c = {{"ground_truths", s.groundTruths}, {"detections", s.detections}, {"hits", s.hits},
                        {"ap", s.groundTruths ? nlohmann::json(s.ap) : nlohmann::json(nullptr)},
                        {"missed_as_other_category", s.missedAsOtherCategory}};
    c["mean_mask_iou"] = s.hits ? nlohmann::json(s.meanMaskIou) : nlohmann::json(nullptr);
    c["code_count"] = s.codeCount;
    c["mean_code_error_l2"] = s.codeCount ? nlohmann::json(s.meanCodeError) : nlohmann::json(nullptr);
    c["mean_reference_code_norm"] = s.codeCount ? nlohmann::json(s.meanReferenceNorm) : nlohmann::json(nullptr);
    perCategory[categoryName(kCategories[i])] = c;
    apByCategory.emplace_back(static_cast<size_t>(s.groundTruths), s.ap);
    if (s.hits) iouSum += s.meanMaskIou, ++iouCats;
    if (s.codeCount) errSum += s.meanCodeError, normSum += s.meanReferenceNorm, ++codeCats;
  }
  j["categories"] = perCategory;
  const std::optional<double> meanAp = meanOverCategoriesWithTruth(apByCategory);
  j["mean"] = {{"ap", meanAp ? nlohmann::json(*meanAp) : nlohmann::json(nullptr)},
               {"mean_mask_iou", iouCats ? nlohmann::json(iouSum / iouCats) : nlohmann::json(nullptr)},
               {"mean_code_error_l2", codeCats ? nlohmann::json(errSum / codeCats) : nlohmann::json(nullptr)},
               {"mean_reference_code_norm", codeCats ? nlohmann::json(normSum / codeCats) : nlohmann::json(nullptr)}};
  j["frames"] = frames;
  j["ms_per_frame"] = msPerFrame;
  j["network_ms_per_frame"] = networkMsPerFrame;
  j["hit_rule"] = "peak centre inside an unmatched ground-truth mask of its category; VOC all-point AP";
  j["mean_rule"] = "over the categories with ground truth in these frames (the others have AP null)";
  return j;
}

DetectorEvaluation evaluateDetector(DetectorModel& model, const std::filesystem::path& sceneDir,
                                    const FieldCodeTable* referenceCodes, int maxFrames,
                                    const std::function<void(int, int)>& onFrame) {
  DetectorEvaluation eval;
  auto prefixes = listNocsFrames(sceneDir);
  if (maxFrames > 0 && static_cast<int>(prefixes.size()) > maxFrames) prefixes.resize(maxFrames);
  std::vector<std::vector<ScoredMatch>> scored(6);
  std::vector<double> iouSum(6, 0), errSum(6, 0), normSum(6, 0);
  double totalMs = 0, networkMs = 0;
  for (size_t f = 0; f < prefixes.size(); ++f) {
    RgbdFrame frame = readNocsFrame(prefixes[f]);
    requireDepthReadings(frame);
    DetectionTiming timing;
    auto dets = model.detect(frame, &timing);
    totalMs += timing.networkMs + timing.decodeMs;
    networkMs += timing.networkMs;
    for (const MetaEntry& e : frame.meta)
      if (e.category != Category::Distractor && cv::countNonZero(frame.mask == e.instanceId) > 0)
        ++eval.categories[categoryIndex(e.category)].groundTruths;
    std::sort(dets.begin(), dets.end(), [](const Detection& a, const Detection& b) { return a.score > b.score; });
    std::vector<int> hitIds, wronglyNamedIds;
    for (const Detection& d : dets) {
      const int ci = categoryIndex(d.category);
      auto& stats = eval.categories[ci];
      ++stats.detections;
      const int u = static_cast<int>(std::lround(d.centerPx.x)), v = static_cast<int>(std::lround(d.centerPx.y));
      bool hit = false;
      if (u >= 0 && v >= 0 && u < frame.mask.cols && v < frame.mask.rows) {
        const int id = frame.mask.at<uint8_t>(v, u);
        const MetaEntry* meta = id != 255 ? frame.metaFor(id) : nullptr;
        if (meta && meta->category != Category::Distractor && meta->category != d.category)
          wronglyNamedIds.push_back(id);
        if (meta && meta->category == d.category && std::find(hitIds.begin(), hitIds.end(), id) == hitIds.end()) {
          hit = true;
          hitIds.push_back(id);
          ++stats.hits;
          cv::Mat gt = frame.mask == id;
          const double inter = cv::countNonZero(gt & d.mask), uni = cv::countNonZero(gt | d.mask);
          iouSum[ci] += uni > 0 ? inter / uni : 0;
          if (referenceCodes)
            if (const auto* ref = referenceCodes->find(meta->model); ref && ref->size() == d.code.size()) {
              double e2 = 0, n2 = 0;
              for (size_t c = 0; c < ref->size(); ++c)
                e2 += (d.code[c] - (*ref)[c]) * (d.code[c] - (*ref)[c]), n2 += (*ref)[c] * (*ref)[c];
              errSum[ci] += std::sqrt(e2);
              normSum[ci] += std::sqrt(n2);
              ++stats.codeCount;
            }
        }
      }
      scored[ci].push_back({d.score, hit});
    }
    std::sort(wronglyNamedIds.begin(), wronglyNamedIds.end());
    wronglyNamedIds.erase(std::unique(wronglyNamedIds.begin(), wronglyNamedIds.end()), wronglyNamedIds.end());
    for (int id : wronglyNamedIds)
      if (std::find(hitIds.begin(), hitIds.end(), id) == hitIds.end())
        ++eval.categories[categoryIndex(frame.metaFor(id)->category)].missedAsOtherCategory;
    ++eval.frames;
    if (onFrame) onFrame(static_cast<int>(f + 1), static_cast<int>(prefixes.size()));
  }
  for (int i = 0; i < 6; ++i) {
    auto& s = eval.categories[i];
    s.ap = dtf::vocAveragePrecision(scored[i], static_cast<size_t>(s.groundTruths));
    if (s.hits) s.meanMaskIou = iouSum[i] / s.hits;
    if (s.codeCount) s.meanCodeError = errSum[i] / s.codeCount, s.meanReferenceNorm = normSum[i] / s.codeCount;
  }
  if (eval.frames) eval.msPerFrame = totalMs / eval.frames, eval.networkMsPerFrame = networkMs / eval.frames;
  return eval;
}

}  // namespace dtf::nets
