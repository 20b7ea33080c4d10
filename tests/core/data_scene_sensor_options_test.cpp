// The real sensor style's switches and additions: with every noise and loss off and no
// quantisation it returns the clean style's depth exactly; quantisation alone moves it by less
// than a disparity step; flying pixels read depths between the two sides of a step; glossy
// highlights and transparent objects lose their depth as their table says; the per-frame
// parameters are drawn in range and from the layout's materials.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/data/sensor_model.h"
#include "core/data/sensor_randomization.h"

namespace dtf {
namespace {

// A far wall (1.2 m) with a near box (0.6 m, instance 1) that has a bright spot at (300, 200), a
// dark patch on the wall, and readings beyond the sensor's range in the corner.
SceneFrameImages boxScene() {
  SceneFrameImages f;
  f.colorBgr = cv::Mat(480, 640, CV_8UC3, cv::Scalar(160, 160, 160));
  f.depthM = cv::Mat(480, 640, CV_32F, cv::Scalar(1.2f));
  f.instanceId = cv::Mat(480, 640, CV_8U, cv::Scalar(255));
  const cv::Rect box(200, 100, 200, 200);
  f.depthM(box).setTo(0.6f);
  f.instanceId(box).setTo(1);
  f.colorBgr(box).setTo(cv::Scalar(120, 120, 120));
  cv::circle(f.colorBgr, cv::Point(300, 200), 12, cv::Scalar(250, 250, 250), cv::FILLED);
  f.colorBgr(cv::Rect(450, 300, 60, 60)).setTo(cv::Scalar(5, 5, 5));
  f.depthM(cv::Rect(0, 0, 20, 20)).setTo(5.0f);
  f.depthM(cv::Rect(20, 0, 20, 20)).setTo(0.1f);
  f.depthM(cv::Rect(40, 0, 20, 20)).setTo(0.0f);
  // A steep plane (grazing incidence) along the bottom rows.
  for (int v = 400; v < 480; ++v)
    for (int u = 0; u < 640; ++u) f.depthM.at<float>(v, u) = 1.2f + 0.05f * (v - 400);
  return f;
}

RealSensorOptions noiseless() {
  RealSensorOptions o;
  o.noiseScale = 0;
  o.quantize = false;
  o.projectorShadows = false;
  o.edgeLossChance = 0;
  o.grazingLoss = false;
  o.darkLoss = false;
  o.maxDropoutBlobs = 0;
  o.minRangeM = 0;
  o.maxRangeM = 1e9;
  return o;
}

TEST(SceneSensorOptions, ZeroNoiseEqualsTheCleanDepth) {
  const CameraIntrinsics k = CameraIntrinsics::real275();
  const SceneFrameImages f = boxScene();
  const cv::Mat clean = applyCleanSensor(f).depthMm;
  EXPECT_EQ(cv::norm(applyRealSensor(f, k, 3, noiseless()).depthMm, clean, cv::NORM_INF), 0);
  // Disparity steps alone: at most half a step (4.2 mm at 1.2 m, 20 mm at the plane's 2.4 m far end).
  RealSensorOptions quantized = noiseless();
  quantized.quantize = true;
  const cv::Mat q = applyRealSensor(f, k, 3, quantized).depthMm;
  cv::Mat diff;
  cv::absdiff(q, clean, diff);
  EXPECT_LE(cv::norm(diff(cv::Rect(0, 20, 640, 380)), cv::NORM_INF), 3);
  EXPECT_GT(cv::norm(diff, cv::NORM_INF), 0);
}

TEST(SceneSensorOptions, FlyingPixelsLieBetweenTheSidesOfAStep) {
  const CameraIntrinsics k = CameraIntrinsics::real275();
  const SceneFrameImages f = boxScene();
  RealSensorOptions o = noiseless();
  o.edgeLossChance = 1.0;
  const cv::Mat dropped = applyRealSensor(f, k, 3, o).depthMm;
  o.flyingPixelChance = 1.0;
  const cv::Mat flying = applyRealSensor(f, k, 3, o).depthMm;
  int between = 0, total = 0;
  for (int v = 110; v < 290; ++v)
    for (int u : {199, 200, 399, 400}) {
      ++total;
      EXPECT_EQ(dropped.at<std::uint16_t>(v, u), 0);
      const int d = flying.at<std::uint16_t>(v, u);
      between += d > 600 && d < 1200;
    }
  EXPECT_EQ(between, total);
  EXPECT_EQ(flying.at<std::uint16_t>(200, 250), 600);  // away from the step: untouched
}

TEST(SceneSensorOptions, GlossyHighlightsAndTransparentObjectsLoseDepth) {
  const CameraIntrinsics k = CameraIntrinsics::real275();
  const SceneFrameImages f = boxScene();
  RealSensorOptions o = noiseless();
  auto lostInSpot = [&](const cv::Mat& d) {
    int lost = 0, total = 0;
    for (int v = 192; v <= 208; ++v)
      for (int u = 292; u <= 308; ++u, ++total) lost += d.at<std::uint16_t>(v, u) == 0;
    return double(lost) / total;
  };
  EXPECT_EQ(lostInSpot(applyRealSensor(f, k, 3, o).depthMm), 0.0);
  o.glossiness[1] = 1.0f;
  const cv::Mat glossy = applyRealSensor(f, k, 3, o).depthMm;
  EXPECT_GT(lostInSpot(glossy), 0.9);
  EXPECT_EQ(cv::countNonZero(glossy(cv::Rect(210, 110, 40, 40)) == 0), 0);  // the matte rest of the box reads
  o.glossiness[1] = 0.0f;
  o.transparent[1] = true;
  const cv::Mat clear = applyRealSensor(f, k, 3, o).depthMm;
  EXPECT_EQ(cv::countNonZero(clear(cv::Rect(205, 105, 190, 190))), 0);
  EXPECT_EQ(clear.at<std::uint16_t>(150, 200), 600);  // the rim is kept
  EXPECT_EQ(clear.at<std::uint16_t>(150, 100), 1200);  // the wall is untouched
}

TEST(SceneSensorOptions, PerFrameParametersAreInRangeAndFollowTheMaterials) {
  SceneLayout layout;
  for (int i = 1; i <= 3; ++i) {
    SceneObject o;
    o.instanceId = i;
    o.appearance.specular = i == 1 ? 0.05f : 0.5f;
    o.distractor = i == 3;
    layout.objects.push_back(o);
  }
  int transparent = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    Rng rng(seed);
    const RealSensorOptions o = sampleRealSensorOptions(layout, rng);
    EXPECT_GE(o.noiseScale, 0.7);
    EXPECT_LE(o.noiseScale, 1.8);
    EXPECT_GE(o.baselineM, 0.05);
    EXPECT_LE(o.baselineM, 0.095);
    EXPECT_LE(o.maxDropoutBlobs, 8);
    EXPECT_GT(o.flyingPixelChance, 0.0);
    EXPECT_EQ(o.glossiness[1], 0.0f);
    EXPECT_FLOAT_EQ(o.glossiness[2], 1.0f);
    EXPECT_FALSE(o.transparent[3]);  // distractors are never made transparent
    transparent += o.transparent[1] + o.transparent[2];
  }
  EXPECT_GT(transparent, 0);
  EXPECT_LT(transparent, 40);  // rare: 3% of 600
  Rng a(5), b(5);
  EXPECT_EQ(sampleRealSensorOptions(layout, a).baselineM, sampleRealSensorOptions(layout, b).baselineM);
}

}  // namespace
}  // namespace dtf
