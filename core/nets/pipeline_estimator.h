// The pose half of the end-to-end pipeline: from a frame's detections (category, score, code v,
// mask) to each object's pose, size, refined code and, optionally, its mesh. Per object: masked
// depth -> points -> optional point classifier (one batched pass) -> pose regression (one batched pass for the frame) -> optional category and
// heading checks -> optional IR refinement -> optional code inference -> optional mesh from the
// field code. runPipeline adds the detector.
#pragma once
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/triangle_mesh.h"
#include "core/io/rgbd_frame.h"
#include "core/nets/detector_model.h"
#include "core/nets/field_model.h"
#include "core/nets/field_query.h"
#include "core/nets/pipeline_category_check.h"
#include "core/nets/pipeline_heading_check.h"
#include "core/nets/pipeline_point_category.h"
#include "core/nets/pose_network.h"
#include "core/nets/refine_iterative.h"

namespace dtf::nets {

struct PipelineOptions {
  int refineIterations = 0;  // IR iterations (0 = the regression alone)
  RefineOptions refine;      // its iterations and poseSubsets fields are replaced by the ones here
  // Random point subsets the pose regression reads per object (estimatePoses; 1 = one pass,
  // about four times faster, and noisier).
  int poseSubsets = 4;
  int minPoints = 32;        // fewer valid depth points under a mask: the object is dropped
  bool trimMaskBleed = true; // drop masked points far from the object (pipeline_object_points.h)
  bool inferCode = false;    // replace the detector's v by auto-decoding the observed points
  PointCategoryOptions pointCategory;  // the point classifier's opinion on it, before the pose stage
  CategoryCheckOptions categoryCheck;  // a second opinion on the detector's category
  HeadingCheckOptions headingCheck;    // the heading of cameras, laptops and mugs from their shape's fit
  bool meshes = false;       // extract each object's mesh (canonical frame)
  FieldMeshOptions mesh;
};

struct PipelineObject {
  Category category = Category::Bottle;
  float score = 0;          // the detector's, times the point classifier's probability of the category when it ran
  float detectorScore = 0;  // the detector's alone
  int detection = -1;       // index into the detections
  Category detectedCategory = Category::Bottle;  // the detector's, before the point classifier and the category check
  std::optional<CategoryProbabilities> pointProbabilities;  // the point classifier's, when it ran on the object
  ObjectPose pose;
  std::vector<float> deformCode;  // v after refinement / inference
  int points = 0;           // valid depth points under the mask
  TriangleMesh mesh;        // canonical (diagonal 1); place with similarityTransform(pose)
};

struct PipelineDrop {
  int detection = -1;
  Category category = Category::Bottle;
  float score = 0;
  std::string reason;
  bool distractor = false;  // the point classifier took it for a distractor (else: too few depth points, or class 0)
};

// Per-stage wall times of one frame, milliseconds (sums over the frame's objects).
struct PipelineTiming {
  double detectorMs = 0, peaksMs = 0, classifierMs = 0, categoryMs = 0, headingMs = 0, poseMs = 0, codeMs = 0, meshMs = 0, refineMs = 0, totalMs = 0;
  int objects = 0;
};

struct PipelineResult {
  std::vector<PipelineObject> objects;  // in detection order
  std::vector<PipelineDrop> dropped;
  PipelineTiming timing;
};

// Throws InputError for frames checkFrameForPose rejects. No detections: empty result.
PipelineResult estimateObjects(PoseNetwork& pose, FieldModel& field, const RgbdFrame& frame,
                               const std::vector<Detection>& detections, const PipelineOptions& options);

// The detector, then estimateObjects.
PipelineResult runPipeline(DetectorModel& detector, PoseNetwork& pose, FieldModel& field, const RgbdFrame& frame,
                           const PipelineOptions& options);

// Detections from the frame's own annotations (mask ids of gt.json, score 1): the pipeline with
// ground-truth masks. v is the field's code for an instance it was trained on, else zeros (the
// category template). Needs frame.gt and frame.mask.
std::vector<Detection> detectionsFromGroundTruth(const RgbdFrame& frame, FieldModel& field);

}  // namespace dtf::nets
