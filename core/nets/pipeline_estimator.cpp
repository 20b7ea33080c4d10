#include "core/nets/pipeline_estimator.h"

#include <algorithm>
#include <chrono>
#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/nets/field_code_inference.h"
#include "core/nets/pipeline_object_points.h"
#include "core/nets/point_classifier_network.h"
#include "core/nets/pose_inference.h"

namespace dtf::nets {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

std::vector<float> tensorToVector(const torch::Tensor& t) {
  torch::Tensor c = t.detach().cpu().to(torch::kFloat).contiguous();
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}
}  // namespace

PipelineResult estimateObjects(PoseNetwork& pose, FieldModel& field, const RgbdFrame& frame,
                               const std::vector<Detection>& detections, const PipelineOptions& o) {
  checkFrameForPose(frame);
  PipelineResult res;
  const int64_t vDim = field.net->deformCodes.size(1);
  // A pose model trained against another field would read its codes as garbage: refuse it.
  if (pose->templateCodeDim() != field.net->categoryCodes.size(1) || pose->deformationCodeDim() != vDim)
    throw InputError("pose model", "was trained for a field with codes of " + std::to_string(pose->templateCodeDim()) + "/" +
                                       std::to_string(pose->deformationCodeDim()) + " values, this field has " +
                                       std::to_string(field.net->categoryCodes.size(1)) + "/" + std::to_string(vDim));
  // An object reaches at most half its box diagonal from its centre; 0.75 of the category's
  // mean diagonal around the median keeps all of it and drops what the mask caught behind it.
  auto trimRadius = [&](Category c) { return 0.75f * pose->meanSizes()[categoryIndex(c)].norm().item<float>(); };
  std::vector<std::vector<Eigen::Vector3f>> masked(detections.size());
  std::vector<Category> named(detections.size());
  std::vector<std::optional<CategoryProbabilities>> probabilities(detections.size());
  for (size_t k = 0; k < detections.size(); ++k) {
    named[k] = detections[k].category;
    if (detections[k].category != Category::Distractor && !detections[k].mask.empty())
      masked[k] = maskedPoints(frame, detections[k].mask);
  }
  if (o.pointCategory.classifier) {
    auto t = Clock::now();
    // The classifier sees the points trimmed with the widest category's radius, so that a bottle
    // the detector called a can is not cut to a can's height before it is looked at.
    float widest = 0;
    for (Category c : kCategories) widest = std::max(widest, trimRadius(c));
    std::vector<std::vector<Eigen::Vector3f>> clouds;
    std::vector<size_t> which;
    for (size_t k = 0; k < detections.size(); ++k) {
      if (static_cast<int>(masked[k].size()) < o.minPoints) continue;
      clouds.push_back(o.trimMaskBleed ? keepPointsNearMedian(masked[k], widest, static_cast<size_t>(o.minPoints)) : masked[k]);
      which.push_back(k);
    }
    std::vector<CategoryProbabilities> p = classifyPoints(*o.pointCategory.classifier, clouds);
    for (size_t i = 0; i < which.size(); ++i) {
      named[which[i]] = chooseCategoryByPoints(named[which[i]], p[i], o.pointCategory);
      probabilities[which[i]] = p[i];
    }
    res.timing.classifierMs = msSince(t);
  }
  std::vector<PoseQuery> queries;
  for (size_t k = 0; k < detections.size(); ++k) {
    const Detection& d = detections[k];
    PipelineDrop drop{static_cast<int>(k), d.category, d.score, ""};
    if (d.category == Category::Distractor) {
      drop.reason = "not one of the six categories";
      res.dropped.push_back(drop);
      continue;
    }
    if (named[k] == Category::Distractor) {
      drop.reason = "the point classifier takes it for a distractor (p = " +
                    std::to_string((*probabilities[k])[kDistractorClass]).substr(0, 4) + ")";
      drop.distractor = true;
      res.dropped.push_back(drop);
      continue;
    }
    const Category category = named[k];
    std::vector<Eigen::Vector3f> pts = std::move(masked[k]);
    if (o.trimMaskBleed) pts = keepPointsNearMedian(pts, trimRadius(category), static_cast<size_t>(o.minPoints));
    if (static_cast<int>(pts.size()) < o.minPoints) {
      drop.reason = std::to_string(pts.size()) + " valid depth points under the mask (fewer than " +
                    std::to_string(o.minPoints) + ")";
      res.dropped.push_back(drop);
      continue;
    }
    PipelineObject obj;
    obj.category = category;
    obj.detectedCategory = d.category;
    obj.pointProbabilities = probabilities[k];
    obj.score = obj.detectorScore = d.score;
    if (probabilities[k] && o.pointCategory.weightScores)
      obj.score *= (*probabilities[k])[static_cast<size_t>(pointClassIndex(category))];
    obj.detection = static_cast<int>(k);
    obj.points = static_cast<int>(pts.size());
    // The detector's v was read for its own category; a renamed object starts from the template
    // (keeping the detector's v instead measured no better on validation, session 13).
    if (category == d.category) obj.deformCode = d.code;
    obj.deformCode.resize(vDim, 0.0f);  // a detector without codes gives the template itself
    PoseQuery q;
    q.category = category;
    q.points = std::move(pts);
    q.templateCode = tensorToVector(field.net->categoryCodes.index({categoryIndex(category)}));
    q.deformCode = obj.deformCode;
    queries.push_back(std::move(q));
    res.objects.push_back(std::move(obj));
  }
  auto t = Clock::now();
  std::vector<ObjectPose> poses = estimatePoses(pose, queries, 1, o.poseSubsets);
  res.timing.poseMs = msSince(t);
  if (o.categoryCheck.enabled) {
    t = Clock::now();
    std::vector<std::vector<Category>> tries;
    for (const PipelineObject& obj : res.objects)
      tries.push_back(categoriesToTry(obj.category, detections[static_cast<size_t>(obj.detection)].categoryScores,
                                      o.categoryCheck));
    auto candidates = fitCategoryCandidates(pose, field, queries, poses, tries, o.categoryCheck);
    for (size_t i = 0; i < res.objects.size(); ++i) {
      const size_t k = chooseCategory(candidates[i], o.categoryCheck);
      if (k == 0) continue;
      // Another category: its g, its pose, and v = 0 (the detector's v was read for the other one).
      const Category c = candidates[i][k].category;
      res.objects[i].category = c;
      res.objects[i].deformCode.assign(static_cast<size_t>(vDim), 0.0f);
      queries[i].category = c;
      queries[i].templateCode = tensorToVector(field.net->categoryCodes.index({categoryIndex(c)}));
      queries[i].deformCode = res.objects[i].deformCode;
      poses[i] = candidates[i][k].pose;
    }
    res.timing.categoryMs = msSince(t);
  }
  if (o.headingCheck.enabled || o.headingCheck.localEnabled) {
    t = Clock::now();
    checkHeadings(field, queries, poses, o.headingCheck);
    res.timing.headingMs = msSince(t);
  }
  for (size_t i = 0; i < res.objects.size(); ++i) {
    PipelineObject& obj = res.objects[i];
    obj.pose = poses[i];
    if (o.refineIterations > 0) {
      t = Clock::now();
      RefineOptions ro = o.refine;
      ro.iterations = o.refineIterations;
      ro.poseSubsets = o.poseSubsets;
      RefineResult r = refinePose(pose, field, queries[i], obj.pose, ro);
      obj.pose = r.pose;
      obj.deformCode = r.deformCode;
      res.timing.refineMs += msSince(t);
    }
    if (o.inferCode) {
      t = Clock::now();
      // The observed points in the canonical frame of the estimated pose, seen along the ray to the object.
      const double s = obj.pose.scale();
      std::vector<Eigen::Vector3f> canonical;
      for (const Eigen::Vector3f& p : queries[i].points)
        canonical.push_back((obj.pose.R.transpose() * (p.cast<double>() - obj.pose.t) / s).cast<float>());
      Eigen::Vector3f view = (obj.pose.R.transpose() * obj.pose.t.normalized()).cast<float>();
      CodeFitResult fit = fitCode(field, obj.category, FitTarget::DeformationCode, fitDataFromObservedPoints(canonical, view),
                                  field.net->categoryCodes.device());
      obj.deformCode = fit.code.deformCode;
      res.timing.codeMs += msSince(t);
    }
    if (o.meshes) {
      t = Clock::now();
      FieldCode code = categoryTemplateCode(field, obj.category);
      code.deformed = true;
      code.deformCode = obj.deformCode;
      obj.mesh = extractFieldMesh(field, code, o.mesh, field.net->categoryCodes.device());
      res.timing.meshMs += msSince(t);
    }
  }
  res.timing.objects = static_cast<int>(res.objects.size());
  res.timing.totalMs = res.timing.classifierMs + res.timing.categoryMs + res.timing.poseMs + res.timing.refineMs + res.timing.codeMs + res.timing.meshMs;
  return res;
}

PipelineResult runPipeline(DetectorModel& detector, PoseNetwork& pose, FieldModel& field, const RgbdFrame& frame,
                           const PipelineOptions& options) {
  checkFrameForPose(frame);
  DetectionTiming dt;
  std::vector<Detection> dets = detector.detect(frame, &dt);
  PipelineResult res = estimateObjects(pose, field, frame, dets, options);
  res.timing.detectorMs = dt.networkMs;
  res.timing.peaksMs = dt.decodeMs;
  res.timing.totalMs += dt.networkMs + dt.decodeMs;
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
    d.code = i >= 0 ? tensorToVector(field.net->deformCodes.index({i})) : std::vector<float>(field.net->deformCodes.size(1), 0.0f);
    cv::Moments m = cv::moments(d.mask, true);
    d.centerPx = m.m00 > 0 ? cv::Point2d(m.m10 / m.m00, m.m01 / m.m00) : cv::Point2d(0, 0);
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace dtf::nets
