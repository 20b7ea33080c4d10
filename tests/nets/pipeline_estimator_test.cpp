#include <gtest/gtest.h>

#include <Eigen/LU>
#include <torch/torch.h>

#include <filesystem>

#include "core/common/error.h"
#include "core/detection/object_points.h"
#include "core/eval/nocs_metrics.h"
#include "nets/pipeline/estimation_stages.h"
#include "nets/pipeline/estimator.h"
#include "nets/pipeline/evaluation.h"
#include "nets/pose/config.h"

using namespace dtf;
using namespace dtf::nets;

namespace {
// An untrained but complete pose network and field: the pipeline's plumbing does not depend on
// how good they are.
struct TinyModels {
  FieldModel field;
  PoseNetwork pose{nullptr};
  TinyModels() : field(smallField(), {"mug_0000"}, {Category::Mug}) {
    PoseConfig c = readPoseConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/pose/tiny.json");
    pose = PoseNetwork(c, field.net->categoryCodes.size(1), field.net->deformCodes.size(1));
    pose->eval();
  }
  static FieldConfig smallField() {
    FieldConfig f;
    f.templateWidth = 16;
    f.templateDepth = 2;
    f.templateCodeDim = 8;
    f.deformWidth = 16;
    f.deformDepth = 2;
    f.deformCodeDim = 4;
    return f;
  }
};

// A 64x48 frame: a flat 16x12 patch at 0.6 m labelled instance 1 (a mug), the rest 0.9 m table.
RgbdFrame syntheticFrame() {
  RgbdFrame f;
  f.prefix = "synthetic/0000";
  f.intrinsics = CameraIntrinsics{60, 60, 31.5, 23.5, 64, 48};
  f.colorBgr = cv::Mat(48, 64, CV_8UC3, cv::Scalar(90, 90, 90));
  f.depthMm = cv::Mat(48, 64, CV_16UC1, cv::Scalar(900));
  f.mask = cv::Mat(48, 64, CV_8UC1, cv::Scalar(255));
  cv::Rect patch(24, 18, 16, 12);
  f.depthMm(patch).setTo(600);
  f.mask(patch).setTo(1);
  GtObject g;
  g.category = Category::Mug;
  g.instanceId = 1;
  g.model = "mug_0000";
  g.pose.t = Eigen::Vector3d(0, 0, 0.65);
  g.pose.size = Eigen::Vector3d(0.1, 0.09, 0.08);
  f.gt = std::vector<GtObject>{g};
  return f;
}
}  // namespace

TEST(PipelineEstimator, AllZeroDepthIsAnInputErrorNamingTheDepthFile) {
  TinyModels m;
  RgbdFrame f = syntheticFrame();
  f.depthMm.setTo(0);
  try {
    estimateObjects(m.pose, m.field, f, {}, {});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("synthetic/0000_depth.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("every pixel"), std::string::npos) << e.what();
  }
}

TEST(PipelineEstimator, ImagesOfDifferentSizesAreAnInputError) {
  TinyModels m;
  RgbdFrame f = syntheticFrame();
  f.colorBgr = cv::Mat(40, 64, CV_8UC3, cv::Scalar(0, 0, 0));
  try {
    checkFrameForPose(f);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("64x40"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("64x48"), std::string::npos) << e.what();
  }
  RgbdFrame g = syntheticFrame();
  Detection d;
  d.mask = cv::Mat(10, 10, CV_8UC1, cv::Scalar(255));
  EXPECT_THROW(estimateObjects(m.pose, m.field, g, {d}, {}), InputError);
}

TEST(PipelineEstimator, NoDetectionsGiveAnEmptyList) {
  TinyModels m;
  PipelineResult r = estimateObjects(m.pose, m.field, syntheticFrame(), {}, {});
  EXPECT_TRUE(r.objects.empty());
  EXPECT_TRUE(r.dropped.empty());
}

TEST(PipelineEstimator, TooFewPointsDropsTheObjectWithAReason) {
  TinyModels m;
  RgbdFrame f = syntheticFrame();
  std::vector<Detection> dets = detectionsFromGroundTruth(f, m.field);
  ASSERT_EQ(dets.size(), 1u);
  PipelineOptions o;
  o.minPoints = 16 * 12 + 1;
  PipelineResult r = estimateObjects(m.pose, m.field, f, dets, o);
  EXPECT_TRUE(r.objects.empty());
  ASSERT_EQ(r.dropped.size(), 1u);
  EXPECT_NE(r.dropped[0].reason.find("192 valid depth points"), std::string::npos) << r.dropped[0].reason;
}

TEST(PipelineEstimator, OutputPassesThroughTheMetrics) {
  TinyModels m;
  RgbdFrame f = syntheticFrame();
  PipelineOptions o;
  o.refineIterations = 1;
  o.refine.alignment.steps = 3;
  PipelineResult r = estimateObjects(m.pose, m.field, f, detectionsFromGroundTruth(f, m.field), o);
  ASSERT_EQ(r.objects.size(), 1u);
  const PipelineObject& obj = r.objects[0];
  EXPECT_EQ(obj.category, Category::Mug);
  EXPECT_EQ(obj.points, 16 * 12);
  EXPECT_NEAR(obj.pose.R.determinant(), 1.0, 1e-3);
  EXPECT_EQ(obj.deformCode.size(), 4u);
  EvalFrame truth{"0000", {EvalObject{Category::Mug, f.gt->at(0).pose, true, 1}}};
  EvalFrame pred{"0000", {EvalObject{obj.category, obj.pose, true, obj.score}}};
  NocsMetrics metrics = evaluateNocs({truth}, {pred}, IouMode::Exact);
  ASSERT_EQ(metrics.perCategory.count(Category::Mug), 1u);
  EXPECT_EQ(metrics.perCategory.at(Category::Mug).numPredictions, 1);
  EXPECT_EQ(metrics.perCategory.at(Category::Mug).numTruths, 1);
  for (double ap : metrics.mAP) {
    EXPECT_GE(ap, 0.0);
    EXPECT_LE(ap, 100.0);
  }
}

TEST(PipelineTiming, TheFramesTotalIsEveryStageButTheMeshes) {
  PipelineTiming t;
  t.detectorMs = 1;
  t.peaksMs = 2;
  t.pointsMs = 4;
  t.classifierMs = 8;
  t.poseMs = 16;
  t.categoryMs = 32;
  t.headingMs = 64;
  t.refineMs = 128;
  t.codeMs = 256;
  t.meshMs = 512;
  EXPECT_EQ(t.totalMs(), 511.0);
  PipelineTiming sum;
  sum += t;
  sum += t;
  EXPECT_EQ(sum.totalMs(), 1022.0);
  EXPECT_EQ(sum.meshMs, 1024.0);
}

TEST(PipelineTiming, TheEvaluationsFpsReadsTheFramesTotal) {
  PipelineEvaluation ev;
  ev.frames = 10;
  ev.time.detectorMs = 1000;
  ev.time.pointsMs = 500;
  ev.time.headingMs = 500;
  ev.time.meshMs = 1e6;
  EXPECT_DOUBLE_EQ(ev.fps(), 5.0);
  EXPECT_DOUBLE_EQ(ev.toJson()["ms_per_frame"]["total"].get<double>(), 200.0);
}

TEST(PipelineEstimator, TimesTheStagesThatRanAndNoOthers) {
  TinyModels m;
  RgbdFrame f = syntheticFrame();
  PipelineOptions o;
  o.refineIterations = 1;
  o.refine.alignment.steps = 2;
  o.meshes = true;
  o.mesh.resolution = 16;
  PipelineResult r = estimateObjects(m.pose, m.field, f, detectionsFromGroundTruth(f, m.field), o);
  ASSERT_EQ(r.objects.size(), 1u);
  const PipelineTiming& t = r.timing;
  EXPECT_EQ(t.objects, 1);
  EXPECT_GT(t.pointsMs, 0);
  EXPECT_GT(t.poseMs, 0);
  EXPECT_GT(t.refineMs, 0);
  EXPECT_GT(t.meshMs, 0);
  EXPECT_EQ(t.detectorMs + t.peaksMs + t.classifierMs + t.categoryMs + t.headingMs + t.codeMs, 0.0);
  EXPECT_DOUBLE_EQ(t.totalMs(), t.pointsMs + t.poseMs + t.refineMs);

  // Without objects the per-object stages take no time, as they did when they ran per object.
  PipelineResult none = estimateObjects(m.pose, m.field, f, {}, o);
  EXPECT_EQ(none.timing.objects, 0);
  EXPECT_EQ(none.timing.refineMs + none.timing.meshMs, 0.0);
}
