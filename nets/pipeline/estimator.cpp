#include "nets/pipeline/estimator.h"

#include <chrono>
#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/detection/object_points.h"
#include "nets/pipeline/estimation_stages.h"

namespace dtf::nets {

namespace {
// Runs one stage and adds its wall time to ms: the one place the estimator reads the clock.
template <class Stage>
void timed(double& ms, Stage&& stage) {
  const auto t = std::chrono::steady_clock::now();
  stage();
  ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// A pose model trained against another field would read its codes as garbage: refuse it.
void requireMatchingCodes(PoseNetwork& pose, FieldModel& field) {
  const int64_t gDim = field.net->categoryCodes.size(1), vDim = field.net->deformCodes.size(1);
  if (pose->templateCodeDim() != gDim || pose->deformationCodeDim() != vDim)
    throw InputError("pose model", "was trained for a field with codes of " + std::to_string(pose->templateCodeDim()) + "/" +
                                       std::to_string(pose->deformationCodeDim()) + " values, this field has " +
                                       std::to_string(gDim) + "/" + std::to_string(vDim));
}
}  // namespace

double PipelineTiming::totalMs() const {
  return detectorMs + peaksMs + pointsMs + classifierMs + categoryMs + headingMs + poseMs + codeMs + refineMs;
}

PipelineTiming& PipelineTiming::operator+=(const PipelineTiming& o) {
  detectorMs += o.detectorMs;
  peaksMs += o.peaksMs;
  pointsMs += o.pointsMs;
  classifierMs += o.classifierMs;
  poseMs += o.poseMs;
  categoryMs += o.categoryMs;
  headingMs += o.headingMs;
  refineMs += o.refineMs;
  codeMs += o.codeMs;
  meshMs += o.meshMs;
  objects += o.objects;
  return *this;
}

PipelineResult estimateObjects(PoseNetwork& pose, FieldModel& field, const RgbdFrame& frame,
                               const std::vector<Detection>& detections, const PipelineOptions& o) {
  checkFrameForPose(frame);
  requireMatchingCodes(pose, field);
  FrameEstimate e(pose, field, frame, detections, o);
  PipelineTiming& ms = e.result.timing;
  timed(ms.pointsMs, [&] { gatherObjectPoints(e); });
  if (o.pointCategory.classifier) timed(ms.classifierMs, [&] { nameByPoints(e); });
  timed(ms.pointsMs, [&] { chooseObjects(e); });
  timed(ms.poseMs, [&] { regressPoses(e); });
  if (o.categoryCheck.enabled) timed(ms.categoryMs, [&] { checkObjectCategories(e); });
  if (o.headingCheck.enabled || o.headingCheck.localEnabled) timed(ms.headingMs, [&] { checkObjectHeadings(e); });
  for (size_t i = 0; i < e.result.objects.size(); ++i) e.result.objects[i].pose = e.poses[i];
  // The per-object stages take no time on a frame without objects.
  const bool any = !e.result.objects.empty();
  if (any && o.refineIterations > 0) timed(ms.refineMs, [&] { refineObjectPoses(e); });
  if (any && o.inferCode) timed(ms.codeMs, [&] { inferObjectCodes(e); });
  if (any && o.meshes) timed(ms.meshMs, [&] { extractObjectMeshes(e); });
  ms.objects = static_cast<int>(e.result.objects.size());
  return std::move(e.result);
}

PipelineResult runPipeline(DetectorModel& detector, PoseNetwork& pose, FieldModel& field, const RgbdFrame& frame,
                           const PipelineOptions& options) {
  checkFrameForPose(frame);
  DetectionTiming dt;
  std::vector<Detection> dets = detector.detect(frame, &dt);
  PipelineResult res = estimateObjects(pose, field, frame, dets, options);
  res.timing.detectorMs = dt.networkMs;
  res.timing.peaksMs = dt.decodeMs;
  return res;
}

std::vector<Detection> detectionsFromGroundTruth(const RgbdFrame& frame, FieldModel& field) {
  if (!frame.gt) throw InputError(frame.prefix + "_gt.json", "ground-truth masks need the frame's gt.json");
  if (frame.mask.empty()) throw InputError(frame.prefix + "_mask.png", "ground-truth masks need the frame's mask");
  std::vector<Detection> out;
  for (const GtObject& g : *frame.gt) {
    if (g.instanceId < 0 || g.category == Category::Distractor) continue;
    Detection d;
    d.category = g.category;
    d.score = 1.0f;
    d.mask = frame.mask == g.instanceId;
    const int i = field.instanceIndex(g.model);
    d.code = i >= 0 ? codeRow(field.net->deformCodes, i) : std::vector<float>(field.net->deformCodes.size(1), 0.0f);
    cv::Moments m = cv::moments(d.mask, true);
    d.centerPx = m.m00 > 0 ? cv::Point2d(m.m10 / m.m00, m.m01 / m.m00) : cv::Point2d(0, 0);
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace dtf::nets
