// Test-time mirror averaging (DetectorModel::mirrorAverage): the averaged heatmap of a mirrored
// frame is exactly the mirror of the frame's averaged heatmap, so the two frames must give the
// same peaks, scores and masks, mirrored; a single pass has no such symmetry.
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/core.hpp>

#include "nets/detector/model.h"
#include "nets/training/torch_runtime.h"
#include "detector_toy_frames.h"

using namespace dtf;
using namespace dtf::nets;

namespace {

DetectorModel untrainedModel() {
  torch::manual_seed(5);
  DetectorConfig c = toy::tinyDetectorConfig();
  // An untrained heatmap stays below the usual threshold: keep every local maximum instead.
  c.scoreThreshold = 0.0;
  c.weakScoreThreshold = 0.0;
  c.topK = 6;
  DetectorModel model(c, torch::kCPU);
  // Fresh weights give a nearly flat heatmap, symmetric or not; random ones of this spread give
  // one that depends on the image.
  torch::NoGradGuard noGrad;
  for (auto& p : model.net->parameters()) p.normal_(0, 0.12);
  return model;
}

std::vector<Detection> byScore(std::vector<Detection> d) {
  std::sort(d.begin(), d.end(), [](const Detection& a, const Detection& b) { return a.score > b.score; });
  return d;
}

DetectorFrame toyFrameOfTwoBoxes(const DetectorConfig& c) {
  return toy::toyFrame(c, {{0, cv::Rect(6, 8, 16, 20)}, {4, cv::Rect(40, 14, 18, 14)}}, 3);
}

// Detections on the frame mirrored left to right.
std::vector<Detection> detectMirrored(DetectorModel& model, const DetectorFrame& f) {
  cv::Mat color, depth;
  cv::flip(f.colorBgr, color, 1);
  cv::flip(f.depthMm, depth, 1);
  return model.detect(color, depth);
}

}  // namespace

TEST(DetectorMirror, AMirroredFrameGivesTheMirroredDetections) {
  configureTorchThreads(1);
  DetectorModel model = untrainedModel();
  model.mirrorAverage = true;
  const DetectorFrame f = toyFrameOfTwoBoxes(model.config);
  const auto original = byScore(model.detect(f.colorBgr, f.depthMm));
  const auto mirrored = byScore(detectMirrored(model, f));
  ASSERT_GT(original.size(), 1u);
  ASSERT_EQ(original.size(), mirrored.size());
  EXPECT_GT(original.front().score - original.back().score, 1e-3) << "a heatmap this flat would prove nothing";
  EXPECT_LT(original.front().score, 0.999f) << "nor would a saturated one";
  const double width = f.colorBgr.cols;
  for (size_t k = 0; k < original.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(original[k].category, mirrored[k].category);
    EXPECT_NEAR(original[k].score, mirrored[k].score, 1e-5);
    EXPECT_NEAR(original[k].centerPx.x, width - 1 - mirrored[k].centerPx.x, 1e-6);
    EXPECT_NEAR(original[k].centerPx.y, mirrored[k].centerPx.y, 1e-6);
    ASSERT_EQ(original[k].categoryScores.size(), mirrored[k].categoryScores.size());
    for (size_t c = 0; c < original[k].categoryScores.size(); ++c)
      EXPECT_NEAR(original[k].categoryScores[c], mirrored[k].categoryScores[c], 1e-5);
    cv::Mat flippedBack;
    cv::flip(mirrored[k].mask, flippedBack, 1);
    EXPECT_EQ(cv::countNonZero(flippedBack != original[k].mask), 0);
    EXPECT_EQ(original[k].code.size(), static_cast<size_t>(model.config.codeSize));
  }
}

TEST(DetectorMirror, OneUnmirroredPassIsNotSymmetricSoTheTestAboveCanFail) {
  configureTorchThreads(1);
  DetectorModel model = untrainedModel();
  const DetectorFrame f = toyFrameOfTwoBoxes(model.config);
  const auto original = byScore(model.detect(f.colorBgr, f.depthMm));
  const auto mirrored = byScore(detectMirrored(model, f));
  ASSERT_FALSE(original.empty());
  ASSERT_FALSE(mirrored.empty());
  double difference = std::abs(original[0].centerPx.x - (f.colorBgr.cols - 1 - mirrored[0].centerPx.x));
  for (size_t k = 0; k < std::min(original.size(), mirrored.size()); ++k)
    difference += std::abs(original[k].score - mirrored[k].score);
  EXPECT_GT(difference, 1e-3);
}
