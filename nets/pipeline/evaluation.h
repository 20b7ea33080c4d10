// The end-to-end evaluation behind `dtf eval --stage pipeline`: the pipeline on every frame of a
// split (the detector's masks, or the ground-truth masks), its objects and the truths through the
// NOCS protocol of core/eval in two IoU modes (exact and the NOCS code's), the Chamfer distance of
// each matched object's reconstruction to its true mesh (canonical frame, 1024 uniform points a
// side, x 1e3), and the pipeline's speed.
#pragma once
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/eval/eval_file.h"
#include "core/eval/nocs_metrics.h"
#include "nets/pipeline/estimator.h"

namespace dtf::nets {

struct PipelineEvalOptions {
  PipelineOptions pipeline;
  bool chamfer = true;      // extract meshes and compare with the truth (costs mesh extraction)
  int chamferPoints = 1024;
  double minMaskIou = 0.3;  // a detection is "the" reconstruction of a truth above this mask IoU
  int maxFrames = 0;        // 0 = all
  // false: frames without ground truth (a user's captures): their predictions only, nothing
  // scored (the frames are read with whatever annotations they have).
  bool groundTruth = true;
};

// What the pipeline knew of a prediction beyond the metrics' fields.
struct PredictionDetail {
  Category detectedCategory = Category::Bottle;             // the detector's name for it
  std::optional<CategoryProbabilities> pointProbabilities;  // the point classifier's, when it ran
  int points = 0;                                           // valid depth points under its mask
  std::vector<float> heatmapScores;                         // the detector's per category at its peak (may be empty)
};

struct PipelineEvaluation {
  int frames = 0;
  bool scored = true;  // false: predictions only (PipelineEvalOptions::groundTruth), exact and nocs empty
  NocsMetrics exact, nocs;
  // The objects the metrics were computed on, per frame; details[f][i] is predictions[f].objects[i]'s.
  std::vector<EvalFrame> truths, predictions;
  std::vector<std::vector<PredictionDetail>> details;
  std::map<Category, std::vector<double>> chamferX1e3;  // per matched object
  PipelineTiming time;  // summed over the frames
  int droppedObjects = 0;      // detections that never reached the pose stage
  int droppedDistractors = 0;  // of those, the ones the point classifier took for distractors
  double fps() const;  // frames per second of time.totalMs()
  // {"exact": METRICS, "nocs": METRICS, "chamfer_x1e3": {"mean", "std", "per_category"}, "fps", ...}
  nlohmann::json toJson() const;
  // The per-category table (IoU25/50/75, 5/2, 5/5, 10/2, 10/5, 10/10, CD) of both IoU modes.
  std::string table() const;
};

// DIR/gt.json and DIR/pred.json in the format of `dtf metrics` (core/eval/eval_file.h), so that
// `dtf metrics --gt DIR/gt.json --pred DIR/pred.json --iou nocs` gives the report's numbers again
// and the objects can be studied one by one. Unscored (no ground truth): pred.json only. Each predicted object also carries
// "detected_category", "points", "heatmap_scores" and, when the classifier ran, "point_probabilities" (kCategories
// order), which `dtf metrics` ignores. Both files are written atomically.
void writePipelineObjects(const std::filesystem::path& dir, const PipelineEvaluation& evaluation);

// detector: null for ground-truth masks. progress(done, total) after each frame.
PipelineEvaluation evaluatePipeline(DetectorModel* detector, PoseNetwork& pose, FieldModel& field,
                                    const std::filesystem::path& dataDir, const std::string& split,
                                    const PipelineEvalOptions& options,
                                    const std::function<void(int, int)>& progress = nullptr);

}  // namespace dtf::nets
