// The shipped models on the shipped demo frame: runs once assets/{detector,pose,field,demo} exist
// (skipped before the weights are trained).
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
  if (!std::filesystem::exists(assets / "pose/pose_manifest.json") || !std::filesystem::exists(assets / "field/manifest.json") ||
      !std::filesystem::exists(assets / "detector/detector.pt") || !std::filesystem::is_directory(assets / "demo"))
    GTEST_SKIP() << "needs the trained models in assets/ and the demo frames in assets/demo";
  std::vector<std::string> frames = listNocsFrames(assets / "demo");
  ASSERT_FALSE(frames.empty());
  torch::set_num_threads(1);
  DetectorModel detector = DetectorModel::load(assets / "detector", torch::kCPU);
  PoseNetwork pose = loadPoseModel(assets / "pose");
  FieldModel field = loadFieldModel(assets / "field");
  RgbdFrame frame = readNocsFrame(frames[0]);
  ASSERT_TRUE(frame.gt.has_value());
  std::vector<Detection> dets = detector.detect(frame.colorBgr, frame.depthMm);
  PipelineResult r = estimateObjects(pose, field, frame, dets, {});
  ASSERT_FALSE(r.objects.empty());
  int matched = 0;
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
        EXPECT_EQ(categoryName(o.category), categoryName(g.category)) << "detection " << o.detection;
        ++matched;
      }
    EXPECT_NEAR(o.pose.R.determinant(), 1.0, 1e-3);
  }
  EXPECT_GT(matched, 0);
}
