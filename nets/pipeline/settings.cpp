#include "nets/pipeline/settings.h"

#include "core/field/category_shape_set.h"
#include "nets/classifier/model_io.h"
#include "nets/detector/model.h"
#include "nets/field/weights_export.h"
#include "nets/pipeline/category_check.h"
#include "nets/pipeline/estimator.h"

namespace dtf::nets {

std::optional<Switch> parseSwitch(const std::string& text) {
  if (text == "auto") return Switch::Auto;
  if (text == "on") return Switch::On;
  if (text == "off") return Switch::Off;
  return std::nullopt;
}

const char* switchName(Switch value) {
  switch (value) {
    case Switch::Auto: return "auto";
    case Switch::On: return "on";
    case Switch::Off: return "off";
  }
  return "auto";
}

namespace {
bool decide(Switch value, bool autoRule) { return value == Switch::On || (value == Switch::Auto && autoRule); }
const char* onOff(bool on) { return on ? "on" : "off"; }
}  // namespace

ResolvedPipelineSettings PipelineSettings::resolve(int refine) const {
  ResolvedPipelineSettings r;
  r.settings = *this;
  r.settings.refineIterations = refine;
  const bool refines = refine > 0;
  r.pointClassifier = pointClassifier;
  r.detectorMirror = decide(detectorMirror, refines);
  r.categoryCheck = decide(categoryCheck, refines && !pointClassifier);
  r.headingCheck = decide(headingCheck, refines);
  r.mugHeading = decide(mugHeading, refines);
  return r;
}

nlohmann::json ResolvedPipelineSettings::toJson() const {
  const PipelineSettings& s = settings;
  nlohmann::json weak = nullptr;
  if (s.weakScoreThreshold) weak = *s.weakScoreThreshold;
  return {{"detector", s.detector},
          {"pose_model", s.pose},
          {"field", s.field},
          {"refine_iterations", s.refineIterations},
          {"refine_steps", s.refineSteps},
          {"refine_scale", onOff(s.refineScale)},
          {"refine_points", s.refinePoints},
          {"pose_subsets", s.poseSubsets},
          {"weak_score_threshold", weak},
          {"detector_mirror", detectorMirror},
          {"point_classifier",
           {{"enabled", pointClassifier},
            {"model", pointClassifier ? s.classifier : ""},
            {"min_probability", s.pointClassifierProbability},
            {"weight_scores", s.pointClassifierScores}}},
          {"category_check",
           {{"enabled", categoryCheck}, {"switch_ratio", s.categorySwitchRatio}, {"min_heatmap_score", s.categoryMinScore}}},
          {"mug_heading", mugHeading},
          {"heading_check",
           {{"enabled", headingCheck},
            {"switch_ratio", s.headingSearch.switchRatio},
            {"coarse_headings", s.headingSearch.coarseHeadings},
            {"fine_rounds", s.headingSearch.fineRounds},
            {"points", s.headingSearch.points},
            {"translation_steps", s.headingSearch.translationSteps}}},
          {"switches",
           {{"detector_mirror", switchName(s.detectorMirror)},
            {"category_check", switchName(s.categoryCheck)},
            {"heading_check", switchName(s.headingCheck)},
            {"mug_heading", switchName(s.mugHeading)}}}};
}

std::shared_ptr<PointClassifier> loadPointClassifierFor(const ResolvedPipelineSettings& resolved) {
  if (!resolved.pointClassifier) return nullptr;
  return std::make_shared<PointClassifier>(loadPointClassifier(resolved.settings.classifier));
}

PipelineOptions pipelineOptions(const ResolvedPipelineSettings& r, FieldModel& field,
                                std::shared_ptr<PointClassifier> classifier,
                                std::shared_ptr<const field::CategoryShapeSet> shapes) {
  const PipelineSettings& s = r.settings;
  PipelineOptions o;
  o.refineIterations = s.refineIterations;
  o.poseSubsets = s.poseSubsets;
  o.refine.alignment.steps = s.refineSteps;
  o.refine.alignment.optimiseScale = s.refineScale;
  o.refine.alignment.maxPoints = s.refinePoints;
  o.pointCategory.classifier = r.pointClassifier ? std::move(classifier) : nullptr;
  o.pointCategory.minProbability = s.pointClassifierProbability;
  o.pointCategory.weightScores = s.pointClassifierScores;
  o.categoryCheck.enabled = r.categoryCheck;
  o.categoryCheck.switchRatio = s.categorySwitchRatio;
  o.categoryCheck.minHeatmapScore = s.categoryMinScore;
  if (o.categoryCheck.enabled) o.categoryCheck.shapes = shapes ? std::move(shapes) : categoryShapeSet(field);
  o.headingCheck.enabled = r.headingCheck;
  o.headingCheck.search = s.headingSearch;
  o.headingCheck.localEnabled = r.mugHeading;
  if (o.headingCheck.enabled || o.headingCheck.localEnabled)
    o.headingCheck.weights = o.categoryCheck.shapes ? o.categoryCheck.shapes->weights() : plainFieldWeights(field);
  return o;
}

void configureDetector(const ResolvedPipelineSettings& r, DetectorModel& detector) {
  if (r.settings.weakScoreThreshold) detector.config.weakScoreThreshold = *r.settings.weakScoreThreshold;
  detector.mirrorAverage = r.detectorMirror;
}

}  // namespace dtf::nets
