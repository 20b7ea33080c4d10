// nets::PipelineSettings: its defaults are the estimator's, resolve() decides each auto switch by
// its rule, pipelineOptions() carries every setting into the estimator's options, and toJson()
// writes the keys the reports are read by.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "nets/detector/model.h"
#include "nets/pipeline/estimator.h"
#include "nets/pipeline/settings.h"
#include "shipped_field_surface.h"

using namespace dtf;
using namespace dtf::nets;

TEST(PipelineSettings, DefaultsAreTheEstimatorsOptions) {
  const PipelineSettings s;
  const PipelineOptions o;
  EXPECT_EQ(s.refineIterations, o.refineIterations);
  EXPECT_EQ(s.poseSubsets, o.poseSubsets);
  EXPECT_EQ(s.refineScale, o.refine.alignment.optimiseScale);
  EXPECT_EQ(s.refineSteps, o.refine.alignment.steps);
  EXPECT_EQ(s.refinePoints, o.refine.alignment.maxPoints);
  EXPECT_EQ(s.pointClassifierProbability, o.pointCategory.minProbability);
  EXPECT_EQ(s.pointClassifierScores, o.pointCategory.weightScores);
  EXPECT_EQ(s.categorySwitchRatio, o.categoryCheck.switchRatio);
  EXPECT_EQ(s.categoryMinScore, o.categoryCheck.minHeatmapScore);
  EXPECT_EQ(s.headingSearch.switchRatio, o.headingCheck.search.switchRatio);
  EXPECT_EQ(s.headingSearch.coarseHeadings, o.headingCheck.search.coarseHeadings);
  EXPECT_EQ(s.headingSearch.points, o.headingCheck.search.points);
}

TEST(PipelineSettings, SwitchesParseAndPrintTheirThreeWords) {
  for (Switch v : {Switch::Auto, Switch::On, Switch::Off}) EXPECT_EQ(parseSwitch(switchName(v)), v);
  EXPECT_FALSE(parseSwitch("maybe").has_value());
  EXPECT_FALSE(parseSwitch("On").has_value());
}

TEST(PipelineSettings, AutoIsOnWithRefinementAndTheCategoryCheckOnlyWithoutThePointClassifier) {
  PipelineSettings s;
  const ResolvedPipelineSettings plain = s.resolve(0);
  EXPECT_FALSE(plain.detectorMirror || plain.categoryCheck || plain.headingCheck || plain.mugHeading);
  EXPECT_TRUE(plain.pointClassifier);
  const ResolvedPipelineSettings refined = s.resolve(2);
  EXPECT_TRUE(refined.detectorMirror && refined.headingCheck && refined.mugHeading);
  EXPECT_FALSE(refined.categoryCheck);  // the point classifier is on
  EXPECT_EQ(refined.settings.refineIterations, 2);
  s.pointClassifier = false;
  EXPECT_TRUE(s.resolve(2).categoryCheck);
  EXPECT_FALSE(s.resolve(0).categoryCheck);
  // On and Off do not depend on refinement.
  s.categoryCheck = s.headingCheck = s.mugHeading = s.detectorMirror = Switch::On;
  const ResolvedPipelineSettings on = s.resolve(0);
  EXPECT_TRUE(on.categoryCheck && on.headingCheck && on.mugHeading && on.detectorMirror);
  s.categoryCheck = s.headingCheck = s.mugHeading = s.detectorMirror = Switch::Off;
  const ResolvedPipelineSettings off = s.resolve(3);
  EXPECT_FALSE(off.categoryCheck || off.headingCheck || off.mugHeading || off.detectorMirror);
}

TEST(PipelineSettings, ToJsonWritesTheReportsKeysAndTheSwitchesAsGiven) {
  PipelineSettings s;
  s.poseSubsets = 2;
  s.weakScoreThreshold = 0.25;
  s.headingCheck = Switch::Off;
  const nlohmann::json j = s.resolve(1).toJson();
  EXPECT_EQ(j["refine_iterations"], 1);
  EXPECT_EQ(j["pose_subsets"], 2);
  EXPECT_EQ(j["weak_score_threshold"], 0.25);
  EXPECT_EQ(j["detector_mirror"], true);
  EXPECT_EQ(j["mug_heading"], true);
  EXPECT_EQ(j["heading_check"]["enabled"], false);
  EXPECT_EQ(j["category_check"]["enabled"], false);
  EXPECT_EQ(j["point_classifier"]["enabled"], true);
  EXPECT_EQ(j["refine_scale"], "off");
  EXPECT_EQ(j["switches"]["heading_check"], "off");
  EXPECT_EQ(j["switches"]["mug_heading"], "auto");
  EXPECT_TRUE(PipelineSettings{}.resolve(0).toJson()["weak_score_threshold"].is_null());
}

TEST(PipelineSettingsShippedField, OptionsCarryEverySettingAndShareTheShapes) {
  torch::set_num_threads(1);
  FieldModel field = test::shippedField();
  PipelineSettings s;
  s.pointClassifier = false;
  s.poseSubsets = 3;
  s.refineSteps = 7;
  s.refinePoints = 100;
  s.refineScale = true;
  s.pointClassifierProbability = 0.5f;
  s.pointClassifierScores = false;
  s.categorySwitchRatio = 0.4f;
  s.categoryMinScore = 0.1f;
  s.headingSearch.coarseHeadings = 6;
  const PipelineOptions o = pipelineOptions(s.resolve(2), field, nullptr);
  EXPECT_EQ(o.refineIterations, 2);
  EXPECT_EQ(o.poseSubsets, 3);
  EXPECT_EQ(o.refine.alignment.steps, 7);
  EXPECT_EQ(o.refine.alignment.maxPoints, 100);
  EXPECT_TRUE(o.refine.alignment.optimiseScale);
  EXPECT_EQ(o.pointCategory.classifier, nullptr);
  EXPECT_EQ(o.pointCategory.minProbability, 0.5f);
  EXPECT_FALSE(o.pointCategory.weightScores);
  EXPECT_TRUE(o.categoryCheck.enabled);
  EXPECT_EQ(o.categoryCheck.switchRatio, 0.4f);
  EXPECT_EQ(o.categoryCheck.minHeatmapScore, 0.1f);
  ASSERT_NE(o.categoryCheck.shapes, nullptr);
  EXPECT_TRUE(o.headingCheck.enabled && o.headingCheck.localEnabled);
  EXPECT_EQ(o.headingCheck.search.coarseHeadings, 6);
  // One export of the field for both checks.
  EXPECT_EQ(o.headingCheck.weights, o.categoryCheck.shapes->weights());
  // Shapes given are reused, not rebuilt.
  EXPECT_EQ(pipelineOptions(s.resolve(2), field, nullptr, o.categoryCheck.shapes).categoryCheck.shapes, o.categoryCheck.shapes);
  // Without refinement nothing optional is built.
  const PipelineOptions plain = pipelineOptions(s.resolve(0), field, nullptr);
  EXPECT_FALSE(plain.categoryCheck.enabled || plain.headingCheck.enabled || plain.headingCheck.localEnabled);
  EXPECT_EQ(plain.categoryCheck.shapes, nullptr);
  EXPECT_EQ(plain.headingCheck.weights, nullptr);
}

TEST(PipelineSettings, TheDetectorTakesTheMirrorAndTheWeakScoreOverride) {
  DetectorModel detector(DetectorConfig{}, torch::kCPU);
  detector.config.weakScoreThreshold = 0.3;
  PipelineSettings s;
  configureDetector(s.resolve(0), detector);
  EXPECT_FALSE(detector.mirrorAverage);
  EXPECT_EQ(detector.config.weakScoreThreshold, 0.3);  // no override: the config's
  s.weakScoreThreshold = 0.0;
  configureDetector(s.resolve(1), detector);
  EXPECT_TRUE(detector.mirrorAverage);
  EXPECT_EQ(detector.config.weakScoreThreshold, 0.0);
}
