// The object points stages of estimateObjects: the depth points under each mask, and, once the
// point classifier has named the detections, the objects that keep enough of them.
#include "core/detection/object_points.h"
#include "nets/pipeline/estimation_stages.h"

namespace dtf::nets {

void gatherObjectPoints(FrameEstimate& e) {
  for (size_t k = 0; k < e.detections.size(); ++k)
    if (e.detections[k].category != Category::Distractor && !e.detections[k].mask.empty())
      e.masked[k] = maskedPoints(e.frame, e.detections[k].mask);
}

void chooseObjects(FrameEstimate& e) {
  const PipelineOptions& o = e.options;
  const int64_t vDim = e.deformCodeDim();
  for (size_t k = 0; k < e.detections.size(); ++k) {
    const Detection& d = e.detections[k];
    PipelineDrop drop{static_cast<int>(k), d.category, d.score, ""};
    if (d.category == Category::Distractor) {
      drop.reason = "not one of the six categories";
      e.result.dropped.push_back(drop);
      continue;
    }
    if (e.named[k] == Category::Distractor) {
      drop.reason = "the point classifier takes it for a distractor (p = " +
                    std::to_string((*e.probabilities[k])[kDistractorClass]).substr(0, 4) + ")";
      drop.distractor = true;
      e.result.dropped.push_back(drop);
      continue;
    }
    const Category category = e.named[k];
    std::vector<Eigen::Vector3f> pts = std::move(e.masked[k]);
    if (o.trimMaskBleed) pts = keepPointsNearMedian(pts, e.trimRadius(category), static_cast<size_t>(o.minPoints));
    if (static_cast<int>(pts.size()) < o.minPoints) {
      drop.reason = std::to_string(pts.size()) + " valid depth points under the mask (fewer than " +
                    std::to_string(o.minPoints) + ")";
      e.result.dropped.push_back(drop);
      continue;
    }
    PipelineObject obj;
    obj.category = category;
    obj.detectedCategory = d.category;
    obj.pointProbabilities = e.probabilities[k];
    obj.score = obj.detectorScore = d.score;
    if (e.probabilities[k] && o.pointCategory.weightScores)
      obj.score *= (*e.probabilities[k])[static_cast<size_t>(pointClassIndex(category))];
    obj.detection = static_cast<int>(k);
    obj.points = static_cast<int>(pts.size());
    // The detector's v was read for its own category; a renamed object starts from the template
    // (keeping the detector's v instead measured no better on validation).
    if (category == d.category) obj.deformCode = d.code;
    obj.deformCode.resize(vDim, 0.0f);  // a detector without codes gives the template itself
    PoseQuery q;
    q.category = category;
    q.points = std::move(pts);
    q.templateCode = e.templateCode(category);
    q.deformCode = obj.deformCode;
    e.queries.push_back(std::move(q));
    e.result.objects.push_back(std::move(obj));
  }
}

}  // namespace dtf::nets
