// `dtf eval detector`: how well the detector finds objects, before any pose. Per category:
//   AP   VOC all-point average precision of the peaks (core/eval/voc_average_precision.h), where a peak is a hit when its centre pixel
//        lies inside the mask of a ground-truth object of its category not already hit by a
//        higher-scoring peak (frame by frame, peaks in descending score);
//   mask IoU of each hit's instance mask against that object's mask (mean over hits);
//   code error ||v_pred - v_ref|| (L2) of each hit whose instance has a reference code, with the
//        mean ||v_ref|| beside it (the error of always answering v = 0) for scale;
// plus the means over the categories and the milliseconds per frame (forward pass + decoding).
#pragma once
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "nets/detector/dataset.h"
#include "nets/detector/model.h"

namespace dtf::nets {

struct DetectorCategoryStats {
  int groundTruths = 0, detections = 0, hits = 0;
  // Objects of this category without a hit that a peak of another category lands on: the
  // detector found the object but named it wrongly (these count as misses in the AP).
  int missedAsOtherCategory = 0;
  double ap = 0, meanMaskIou = 0;
  int codeCount = 0;
  double meanCodeError = 0, meanReferenceNorm = 0;
};

struct DetectorEvaluation {
  std::vector<DetectorCategoryStats> categories = std::vector<DetectorCategoryStats>(6);
  int frames = 0;
  double msPerFrame = 0, networkMsPerFrame = 0;
  nlohmann::json toJson() const;  // per-category entries, "mean", timing, settings
};

// referenceCodes: the field's codes by instance name (null: no code error). onFrame(done, total).
DetectorEvaluation evaluateDetector(DetectorModel& model, const std::filesystem::path& sceneDir,
                                    const FieldCodeTable* referenceCodes, int maxFrames = 0,
                                    const std::function<void(int, int)>& onFrame = {});

}  // namespace dtf::nets
