// The stages of estimateObjects (nets/pipeline/estimator.h), in the order it runs them, and the
// one frame's state they hand each other. Each stage reads and extends a FrameEstimate; which
// stages run and how long each takes is decided in estimateObjects alone. The stages live by
// concept: stage_object_points.cpp (the depth points under each mask and the objects that keep
// enough of them), stage_point_classifier.cpp, stage_pose.cpp (the regression and IR),
// stage_checks.cpp (the category and heading checks), stage_shape.cpp (code inference, meshes);
// FrameEstimate's own helpers in estimation_stages.cpp.
#pragma once
#include <torch/torch.h>

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "nets/pipeline/estimator.h"

namespace dtf::nets {

struct FrameEstimate {
  FrameEstimate(PoseNetwork& pose, FieldModel& field, const RgbdFrame& frame, const std::vector<Detection>& detections,
                const PipelineOptions& options);

  PoseNetwork& pose;
  FieldModel& field;
  const RgbdFrame& frame;
  const std::vector<Detection>& detections;
  const PipelineOptions& options;

  // Per detection, until the objects are chosen.
  std::vector<std::vector<Eigen::Vector3f>> masked;  // depth points under the mask (none for distractors)
  std::vector<Category> named;                       // the detector's category, or the point classifier's
  std::vector<std::optional<CategoryProbabilities>> probabilities;  // the point classifier's, where it ran

  // Per object, parallel to result.objects: what the pose regression reads, and its estimate
  // until the checks are done (then it is each object's pose).
  std::vector<PoseQuery> queries;
  std::vector<ObjectPose> poses;

  PipelineResult result;

  int64_t deformCodeDim() const;
  // g of the category, as the pose regression reads it.
  std::vector<float> templateCode(Category category) const;
  // An object reaches at most half its box diagonal from its centre; 0.75 of the category's
  // mean diagonal around the median keeps all of it and drops what the mask caught behind it.
  float trimRadius(Category category) const;
};

// Row `row` of a code table (categoryCodes, deformCodes) as floats.
std::vector<float> codeRow(const torch::Tensor& codes, int64_t row);

// masked: the depth points under each detection's mask.
void gatherObjectPoints(FrameEstimate& e);
// named, probabilities: the point classifier's opinion on each detection with enough points.
void nameByPoints(FrameEstimate& e);
// result.objects, result.dropped, queries: each detection that is one of the six categories by
// its final name and keeps options.minPoints after trimming becomes an object; the others are
// dropped with the reason.
void chooseObjects(FrameEstimate& e);
// poses: the pose regression, one batched pass for the frame's objects.
void regressPoses(FrameEstimate& e);
// The category check: an object another category's shape fits clearly better is renamed, with
// that category's g, its pose and v = 0.
void checkObjectCategories(FrameEstimate& e);
// The heading check on poses.
void checkObjectHeadings(FrameEstimate& e);
// Each object's pose and v after options.refineIterations iterations of IR.
void refineObjectPoses(FrameEstimate& e);
// Each object's v auto-decoded from its observed points.
void inferObjectCodes(FrameEstimate& e);
// Each object's mesh from its code (canonical frame).
void extractObjectMeshes(FrameEstimate& e);

}  // namespace dtf::nets
