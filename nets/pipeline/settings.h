// What the pipeline runs with, defined once for every entry point (`dtf detect`, `dtf eval
// pipeline`, `dtf bench`, the viewer's Detect): the model folders and every option with its
// default, the optional stages as Auto/On/Off switches. resolve() decides each Auto in one place,
// pipelineOptions() turns the result and the loaded models into the estimator's options, and
// toJson() is what the reports write about it.
// Free of libtorch headers (the viewer's option parsing includes it): the models are declared
// only, and the defaults are those of the estimator's option structs, which
// tests/nets/pipeline_settings_test.cpp holds them to.
#pragma once
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/field/heading_search.h"

namespace dtf::field {
class CategoryShapeSet;
}

namespace dtf::nets {

class DetectorModel;
struct FieldModel;
class PointClassifier;
struct PipelineOptions;

// An optional stage: Auto leaves it to resolve(), by the rule of its field in PipelineSettings.
enum class Switch { Auto, On, Off };

// "auto", "on", "off"; nullopt for anything else (the caller names the option in its error).
std::optional<Switch> parseSwitch(const std::string& text);
const char* switchName(Switch value);

struct ResolvedPipelineSettings;

struct PipelineSettings {
  // Model folders. Entry points fill in their defaults (the shipped models) before parsing.
  std::string detector, pose, field, classifier;

  int refineIterations = 0;  // IR iterations (0 = the pose regression alone)
  int poseSubsets = 4;  // PipelineOptions::poseSubsets
  // Each IR alignment's size (SdfAlignmentOptions::optimiseScale, steps, maxPoints).
  bool refineScale = false;
  int refineSteps = 30;
  int refinePoints = 512;

  // Overrides the detector config's weakScoreThreshold when set.
  std::optional<double> weakScoreThreshold;
  // DetectorModel::mirrorAverage. Auto: on with refinement, whose cost dwarfs the second
  // detector pass's; off without, where that pass would cost a fifth of the frame.
  Switch detectorMirror = Switch::Auto;

  // The point classifier's opinion on each detection's category (PointCategoryOptions).
  bool pointClassifier = true;
  float pointClassifierProbability = 0.9f;  // minProbability
  bool pointClassifierScores = true;        // weightScores

  // The category check (CategoryCheckOptions). Auto: on with refinement when the point classifier
  // is off; with the classifier on, the check renamed more objects away from their true category
  // than towards it (docs/HISTORY.md).
  Switch categoryCheck = Switch::Auto;
  float categorySwitchRatio = 0.6f;  // switchRatio
  float categoryMinScore = 0.02f;    // minHeatmapScore

  // The all-round heading check of cameras and laptops and the local one of mugs
  // (HeadingCheckOptions::enabled, localEnabled). Auto: on with refinement, beside whose cost
  // theirs is small.
  Switch headingCheck = Switch::Auto;
  field::HeadingSearchOptions headingSearch;
  Switch mugHeading = Switch::Auto;

  // Every Auto decided for a run with this many refinement iterations.
  ResolvedPipelineSettings resolve(int refineIterations) const;
};

struct ResolvedPipelineSettings {
  PipelineSettings settings;  // as given (Auto included); its refineIterations is replaced by the run's
  bool detectorMirror = false, pointClassifier = false, categoryCheck = false, headingCheck = false,
       mugHeading = false;

  // The settings and what they resolved to. The keys are those of `dtf eval pipeline`'s report
  // ("refine_iterations", "pose_subsets", "detector_mirror": bool, "mug_heading": bool,
  // "point_classifier": {...}, "category_check": {...}, "heading_check": {...}, ...); the switches
  // as given are under "switches". "weak_score_threshold" is the override, null without one.
  nlohmann::json toJson() const;
};

// The point classifier the settings ask for: null when they leave it off, else the one in
// settings.classifier (InputError naming the missing file when it is not a classifier folder).
std::shared_ptr<PointClassifier> loadPointClassifierFor(const ResolvedPipelineSettings& resolved);

// The estimator's options for resolved settings and the loaded models. The category check's shapes
// are `shapes` when given, else built from the field when the check runs; the heading checks'
// field weights are those shapes' when there are any, else exported from the field. Callers that
// run many frames call this once per setting and keep the result.
PipelineOptions pipelineOptions(const ResolvedPipelineSettings& resolved, FieldModel& field,
                                std::shared_ptr<PointClassifier> classifier,
                                std::shared_ptr<const field::CategoryShapeSet> shapes = nullptr);

// The detector's side of the settings: its mirrored second pass and the weak-score override.
void configureDetector(const ResolvedPipelineSettings& resolved, DetectorModel& detector);

}  // namespace dtf::nets
