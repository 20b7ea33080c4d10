// The shipped models on the first shipped demo frame: the detections that lie on an object name
// its category at the shipped detector's level, and every pose is a proper rotation.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <torch/torch.h>

#include <filesystem>

#include "core/io/nocs_frame_reader.h"
#include "core/nets/detector_model.h"
#include "core/nets/field_model_io.h"
#include "core/nets/pipeline_estimator.h"
#include "core/nets/pose_model_io.h"

using namespace dtf;
using namespace dtf::nets;

TEST(PipelineDemo, DetectOnADemoFrameFindsTheTrueCategories) {
  const std::filesystem::path root(DTF_SOURCE_DIR);
  const auto assets = root / "assets";
  // The shipped models and demo frames are part of the repository: their absence is a failure.
  ASSERT_TRUE(std::filesystem::exists(assets / "pose/pose_manifest.json"));
  ASSERT_TRUE(std::filesystem::exists(assets / "field/model/manifest.json"));
  ASSERT_TRUE(std::filesystem::exists(assets / "detector/detector.pt"));
  std::vector<std::string> frames = listNocsFrames(assets / "demo/clean");
  ASSERT_FALSE(frames.empty());
  torch::set_num_threads(1);
  DetectorModel detector = DetectorModel::load(assets / "detector", torch::kCPU);
  PoseNetwork pose = loadPoseModel(assets / "pose");
  FieldModel field = loadFieldModel(assets / "field/model");
  RgbdFrame frame = readNocsFrame(frames[0]);
  ASSERT_TRUE(frame.gt.has_value());
  std::vector<Detection> dets = detector.detect(frame.colorBgr, frame.depthMm);
  PipelineResult r = estimateObjects(pose, field, frame, dets, {});
  ASSERT_FALSE(r.objects.empty());
  int matched = 0, right = 0;
  for (const PipelineObject& o : r.objects) {
    // The true object under this detection: the instance id covering most of its mask.
    const cv::Mat& mask = dets[o.detection].mask;
    int bestId = -1, bestCount = 0;
    for (const GtObject& g : *frame.gt) {
      const int n = cv::countNonZero(mask & (frame.mask == g.instanceId));
      if (n > bestCount) bestCount = n, bestId = g.instanceId;
    }
    if (bestId < 0) continue;  // a false positive on the background: not a category question
    for (const GtObject& g : *frame.gt)
      if (g.instanceId == bestId) {
        right += o.category == g.category;
        ++matched;
      }
    EXPECT_NEAR(o.pose.R.determinant(), 1.0, 1e-3);
  }
  // The shipped detector is small (mean AP 0.42 on the clean test split) and over-calls mugs: on
  // this frame 5 of its 10 detections that sit on an object name that object's category. The
  // bound guards that level (a broken detector or mask decoding gets about 1 in 6).
  EXPECT_GE(matched, 3);
  EXPECT_GE(5 * right, 2 * matched) << right << " of " << matched << " detections have the true category";
}

TEST(PipelineDemo, TheCategoryCheckRenamesOnlyWithTheDetectorsCategoryKept) {
  const auto assets = std::filesystem::path(DTF_SOURCE_DIR) / "assets";
  std::vector<std::string> frames = listNocsFrames(assets / "demo/clean");
  ASSERT_FALSE(frames.empty());
  torch::set_num_threads(1);
  DetectorModel detector = DetectorModel::load(assets / "detector", torch::kCPU);
  PoseNetwork pose = loadPoseModel(assets / "pose");
  FieldModel field = loadFieldModel(assets / "field/model");
  RgbdFrame frame = readNocsFrame(frames[0]);
  std::vector<Detection> dets = detector.detect(frame.colorBgr, frame.depthMm);
  for (const Detection& d : dets) EXPECT_EQ(d.categoryScores.size(), kCategories.size());
  PipelineOptions checked;
  checked.categoryCheck.enabled = true;
  PipelineResult plain = estimateObjects(pose, field, frame, dets, {});
  PipelineResult r = estimateObjects(pose, field, frame, dets, checked);
  ASSERT_EQ(r.objects.size(), plain.objects.size());
  for (size_t i = 0; i < r.objects.size(); ++i) {
    const PipelineObject& o = r.objects[i];
    EXPECT_EQ(o.detectedCategory, dets[o.detection].category);
    if (o.category == o.detectedCategory) continue;
    // A renamed object: a category the heatmap found plausible, v reset to its template's.
    EXPECT_GE(dets[o.detection].categoryScores[categoryIndex(o.category)], checked.categoryCheck.minHeatmapScore);
    for (float x : o.deformCode) EXPECT_EQ(x, 0.0f);
    EXPECT_NEAR(o.pose.R.determinant(), 1.0, 1e-3);
  }
}
