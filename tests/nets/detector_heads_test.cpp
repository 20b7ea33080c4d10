// The detector's pieces on constructed inputs: peak extraction, the fused segmentation and its
// loss, Gaussian targets, keypoints on concave masks, the mask-to-peak rule, and the config.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/nets/detector_losses.h"
#include "core/nets/detector_mask_assignment.h"
#include "core/nets/detector_peaks.h"
#include "core/nets/torch_runtime.h"
#include "detector_toy_frames.h"

using namespace dtf::nets;

namespace {
// A 3x3 bump: `peak` at (x, y), 0.8 * peak at the 8 neighbours.
void plant(torch::Tensor& hm, int c, int x, int y, float peak) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) hm[c][y + dy][x + dx] = (dx || dy) ? 0.8f * peak : peak;
}
}  // namespace

TEST(DetectorPeaks, FindsPlantedPeaksAndSuppressesTheirNeighbours) {
  auto hm = torch::zeros({6, 20, 24});
  plant(hm, 0, 5, 5, 0.9f);
  plant(hm, 3, 15, 12, 0.6f);
  plant(hm, 5, 20, 16, 0.2f);  // below the threshold
  PeakOptions o;
  o.scoreThreshold = 0.3;
  auto peaks = extractPeaks(hm, o);
  ASSERT_EQ(peaks.size(), 2u);  // the neighbours at 0.72 and 0.48 are not local maxima
  EXPECT_EQ(peaks[0].categoryIndex, 0);
  EXPECT_EQ(peaks[0].x, 5);
  EXPECT_EQ(peaks[0].y, 5);
  EXPECT_FLOAT_EQ(peaks[0].score, 0.9f);
  EXPECT_EQ(peaks[1].categoryIndex, 3);
  EXPECT_EQ(peaks[1].x, 15);
  EXPECT_EQ(peaks[1].y, 12);
  o.topK = 1;
  EXPECT_EQ(extractPeaks(hm, o).size(), 1u);
}

TEST(DetectorPeaks, MinimumDistanceKeepsTheStrongerOfTwoCloseMaxima) {
  auto hm = torch::zeros({6, 20, 20});
  hm[1][10][10] = 0.9f;
  hm[2][10][12] = 0.7f;  // another category, 2 cells away: a second local maximum
  PeakOptions o;
  EXPECT_EQ(extractPeaks(hm, o).size(), 2u);
  o.minDistance = 3;
  auto peaks = extractPeaks(hm, o);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_EQ(peaks[0].categoryIndex, 1);
}

TEST(DetectorPeaks, EmptyHeatmapGivesNoPeak) {
  EXPECT_TRUE(extractPeaks(torch::zeros({6, 8, 8}), PeakOptions{}).empty());
  EXPECT_TRUE(extractPeaks(torch::full({6, 8, 8}, 0.1f), PeakOptions{}).empty());
}

TEST(DetectorSegmentation, FusionIsTheProductOfTheTwoSigmoidsAtInputSize) {
  configureTorchThreads(1);
  torch::manual_seed(1);
  DetectorConfig c = toy::tinyDetectorConfig();
  DetectorNet net(c);
  net->eval();
  auto out = net->forward(torch::randn({2, 3, c.inputHeight, c.inputWidth}), torch::randn({2, 2, c.inputHeight, c.inputWidth}));
  EXPECT_EQ(out.heatmapLogits.sizes(), (std::vector<int64_t>{2, 6, c.outputHeight(), c.outputWidth()}));
  EXPECT_EQ(out.codes.sizes(), (std::vector<int64_t>{2, c.codeSize, c.outputHeight(), c.outputWidth()}));
  EXPECT_EQ(out.segGlobalLogits.sizes(), (std::vector<int64_t>{2, 1, c.inputHeight, c.inputWidth}));
  auto s = out.segmentation();
  EXPECT_TRUE(torch::allclose(s, torch::sigmoid(out.segGlobalLogits) * torch::sigmoid(out.segLocalLogits)));
  // The log-space loss equals plain BCE on that product.
  auto target = (torch::rand_like(s) > 0.5).to(torch::kFloat);
  auto reference = torch::binary_cross_entropy(s, target);
  EXPECT_NEAR(fusedSegmentationLoss(out.segGlobalLogits, out.segLocalLogits, target).item<float>(),
              reference.item<float>(), 1e-4);
}

TEST(DetectorSegmentation, FocalLossMatchesTheFormulaOnOnePixel) {
  // One keypoint (target 1, p = 0.5) and one negative (target 0.5, p = 0.25).
  auto logits = torch::tensor({0.0f, std::log(0.25f / 0.75f)});
  auto target = torch::tensor({1.0f, 0.5f});
  const double pos = std::pow(0.5, 2) * std::log(0.5);
  const double neg = std::pow(0.5, 4) * std::pow(0.25, 2) * std::log(0.75);
  EXPECT_NEAR(heatmapFocalLoss(logits, target).item<float>(), -(pos + neg), 1e-6);
}

TEST(DetectorTargets, GaussianPeaksAtTheKeypointAndCarriesTheCode) {
  DetectorInstance inst;
  inst.categoryIndex = 2;
  inst.center = cv::Point2f(10, 7);
  inst.boxWidth = 12;
  inst.boxHeight = 10;
  inst.code = {1, -2, 3};
  const double r = gaussianRadius(10, 12, 0.7);
  EXPECT_GT(r, 1.0);
  auto t = makeDetectorTargets({inst}, 24, 16, 3, 0.7);
  EXPECT_EQ(t.heatmap[2][7][10].item<float>(), 1.0f);
  EXPECT_EQ(t.heatmap.sum().item<float>(), t.heatmap[2].sum().item<float>());  // other channels empty
  EXPECT_FLOAT_EQ(t.heatmap[2][7][11].item<float>(), t.heatmap[2][7][9].item<float>());
  EXPECT_LT(t.heatmap[2][7][11].item<float>(), 1.0f);
  EXPECT_EQ(t.codes[1][7][10].item<float>(), -2.0f);
  EXPECT_EQ(t.codeWeight[0][7][10].item<float>(), 1.0f);
  EXPECT_EQ(t.codeWeight[0][0][0].item<float>(), 0.0f);
}

TEST(DetectorTargets, KeypointOfAConcaveMaskLiesOnTheMask) {
  // A "C": its centroid is in the hollow.
  cv::Mat mask(40, 40, CV_8UC1, cv::Scalar(255));
  mask(cv::Rect(5, 5, 30, 6)).setTo(3);
  mask(cv::Rect(5, 29, 30, 6)).setTo(3);
  mask(cv::Rect(5, 5, 6, 30)).setTo(3);
  cv::Point2d k;
  cv::Rect box;
  ASSERT_TRUE(objectKeypoint(mask, 3, k, box));
  EXPECT_EQ(mask.at<uint8_t>(static_cast<int>(std::lround(k.y)), static_cast<int>(std::lround(k.x))), 3);
  EXPECT_EQ(box, cv::Rect(5, 5, 30, 30));
  EXPECT_FALSE(objectKeypoint(mask, 4, k, box));
}

TEST(DetectorMasks, ForegroundIsSplitAmongPeaksByComponentAndDistance) {
  cv::Mat fg(60, 100, CV_8UC1, cv::Scalar(0));
  fg(cv::Rect(10, 10, 40, 20)).setTo(255);  // two touching objects, peaks at x = 20 and x = 40
  fg(cv::Rect(70, 10, 10, 10)).setTo(255);  // its own peak
  fg(cv::Rect(70, 40, 6, 6)).setTo(255);    // no peak, 25 px from the peak at (75, 15): dropped
  fg(cv::Rect(81, 12, 3, 3)).setTo(255);    // no peak, 6.1 px from (75, 15): adopted
  std::vector<cv::Point2d> peaks = {{20, 20}, {40, 20}, {75, 15}};
  cv::Mat labels = assignForegroundToPeaks(fg, peaks, 8.0);
  EXPECT_EQ(labels.at<int>(20, 12), 0);
  EXPECT_EQ(labels.at<int>(20, 29), 0);  // nearer 20 than 40
  EXPECT_EQ(labels.at<int>(20, 31), 1);
  EXPECT_EQ(labels.at<int>(15, 75), 2);
  EXPECT_EQ(labels.at<int>(42, 72), -1);  // dropped: no peak within 8 px
  EXPECT_EQ(labels.at<int>(13, 82), 2);   // adopted
  EXPECT_EQ(labels.at<int>(0, 0), -1);
  EXPECT_EQ(cv::countNonZero(labels == 0), 21 * 20);  // x = 10..30 (a tie at 30 goes to the first)
  EXPECT_EQ(cv::countNonZero(labels == -1), 60 * 100 - 40 * 20 - 100 - 9);
}

TEST(DetectorConfig, RoundTripsAndRejectsTyposAndBadValues) {
  DetectorConfig c;
  c.baseWidth = 24;
  c.scoreThreshold = 0.25;
  DetectorConfig back = detectorConfigFromJson(detectorConfigToJson(c), "test");
  EXPECT_EQ(back.baseWidth, 24);
  EXPECT_DOUBLE_EQ(back.scoreThreshold, 0.25);
  EXPECT_THROW(detectorConfigFromJson({{"baseWidht", 16}}, "x.json"), dtf::InputError);
  EXPECT_THROW(detectorConfigFromJson({{"baseWidth", 1.5}}, "x.json"), dtf::InputError);
  EXPECT_THROW(detectorConfigFromJson({{"inputWidth", 100}}, "x.json"), dtf::InputError);  // not a multiple of 8
  try {
    detectorConfigFromJson({{"scoreThreshold", 2}}, "x.json");
    FAIL();
  } catch (const dtf::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scoreThreshold"), std::string::npos);
  }
}
