// The shipped models on the first shipped demo frame: the detections that lie on an object name
// its category at the shipped detector's level, and every pose is a proper rotation.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <torch/torch.h>

#include <filesystem>

#include "core/io/nocs_frame_reader.h"
#include "nets/detector/model.h"
#include "nets/field/model_io.h"
#include "nets/pipeline/estimator.h"
#include "nets/pose/model_io.h"

using namespace dtf;
using namespace dtf::nets;

namespace {
// The shipped models (part of the repository: their absence is a failure) and the first demo frame.
class PipelineDemo : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    torch::set_num_threads(1);
    const auto assets = std::filesystem::path(DTF_SOURCE_DIR) / "assets";
    if (!std::filesystem::exists(assets / "pose/pose_manifest.json") ||
        !std::filesystem::exists(assets / "field/model/manifest.json") ||
        !std::filesystem::exists(assets / "detector/detector.pt"))
      return;
    std::vector<std::string> frames = listNocsFrames(assets / "demo/clean");
    if (frames.empty()) return;
    models_ = new Models{DetectorModel::load(assets / "detector", torch::kCPU), loadPoseModel(assets / "pose"),
                         loadFieldModel(assets / "field/model"), readNocsFrame(frames[0])};
  }
  static void TearDownTestSuite() {
    delete models_;
    models_ = nullptr;
  }
  void SetUp() override { ASSERT_NE(models_, nullptr) << "the shipped models or demo frames are missing"; }

  struct Models {
    DetectorModel detector;
    PoseNetwork pose;
    FieldModel field;
    RgbdFrame frame;
  };
  static Models* models_;
};
PipelineDemo::Models* PipelineDemo::models_ = nullptr;
}  // namespace

TEST_F(PipelineDemo, DetectOnADemoFrameFindsTheTrueCategories) {
  auto& [detector, pose, field, frame] = *models_;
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

TEST_F(PipelineDemo, TheCategoryCheckRenamesOnlyWithTheDetectorsCategoryKept) {
  auto& [detector, pose, field, frame] = *models_;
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
