// The pose half of the end-to-end pipeline: from a frame's detections (category, score, code v,
// mask) to each object's pose, size, refined code and, optionally, its mesh. Per object: masked
// depth -> points -> optional point classifier (one batched pass) -> pose regression (one batched
// pass for the frame) -> optional category and heading checks -> optional IR refinement ->
// optional code inference -> optional mesh from the field code. runPipeline adds the detector.
//
// estimateObjects is only the sequence: each stage is a function of nets/pipeline/estimation_stages.h
// working on one frame's FrameEstimate, in a file per concept (stage_object_points.cpp,
// stage_point_classifier.cpp, stage_pose.cpp, stage_checks.cpp, stage_shape.cpp), so that a stage
// reads on its own and the order, the options that switch stages on and the timing of every stage
// stay in one place (estimator.cpp).
#pragma once
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/triangle_mesh.h"
#include "core/io/rgbd_frame.h"
#include "nets/detector/model.h"
#include "nets/field/model.h"
#include "nets/field/query.h"
#include "nets/pipeline/category_check.h"
#include "nets/pipeline/heading_check.h"
#include "nets/pipeline/point_category.h"
#include "nets/pipeline/refine_iterative.h"
#include "nets/pose/network.h"

namespace dtf::nets {

struct PipelineOptions {
  int refineIterations = 0;  // IR iterations (0 = the regression alone)
  RefineOptions refine;      // how each IR iteration aligns the shape and picks the inliers
  // Random point subsets the pose regression reads per object, in the first pass and in IR's
  // re-runs (estimatePoses; 1 = one pass, about four times faster, and noisier).
  int poseSubsets = 4;
  int minPoints = 32;        // fewer valid depth points under a mask: the object is dropped
  bool trimMaskBleed = true; // drop masked points far from the object (core/detection/object_points.h)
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

// Per-stage wall times, milliseconds, of one frame (or summed over frames). A stage that did not
// run took 0.
struct PipelineTiming {
  double detectorMs = 0, peaksMs = 0;  // the network; the peaks and masks
  double pointsMs = 0;                 // the depth points under the masks, trimming, the objects' queries
  double classifierMs = 0, poseMs = 0, categoryMs = 0, headingMs = 0, refineMs = 0, codeMs = 0;
  double meshMs = 0;
  int objects = 0;
  // The time of the frame, the one every report uses (the FPS of `dtf eval` and `dtf bench`):
  // every stage but the meshes, which only the reconstruction's evaluation and export need.
  double totalMs() const;
  PipelineTiming& operator+=(const PipelineTiming& other);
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
