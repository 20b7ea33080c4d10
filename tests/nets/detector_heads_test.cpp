// The detector's pieces on constructed inputs: peak extraction, the fused segmentation and its
// loss, Gaussian targets, keypoints on concave masks, the mask-to-peak rule, and the config.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/detection/mask_assignment.h"
#include "nets/detector/losses.h"
#include "nets/detector/model.h"
#include "nets/detector/peaks.h"
#include "nets/training/torch_runtime.h"
#include "detector_toy_frames.h"

using namespace dtf;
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

TEST(DetectorPeaks, APerPeakRadiusSuppressesWithinTheStrongerPeaksRadiusOnly) {
  auto hm = torch::zeros({6, 40, 40});
  hm[4][10][10] = 0.9f;  // a laptop: radius 6 cells
  hm[4][10][15] = 0.8f;  // 5 cells away: its duplicate, suppressed
  hm[3][30][10] = 0.7f;  // a can: radius 2 cells
  hm[3][30][13] = 0.6f;  // 3 cells away: a second can, kept
  PeakOptions o;
  o.minDistance = 1;
  o.radiusOf = [](const HeatmapPeak& p) { return p.categoryIndex == 4 ? 6.0 : 2.0; };
  auto peaks = extractPeaks(hm, o);
  ASSERT_EQ(peaks.size(), 3u);
  EXPECT_EQ(peaks[0].x, 10);
  EXPECT_EQ(peaks[1].y, 30);
  EXPECT_EQ(peaks[2].x, 13);
  // Without it, minDistance alone keeps all four.
  o.radiusOf = nullptr;
  EXPECT_EQ(extractPeaks(hm, o).size(), 4u);
}

TEST(DetectorPeaks, TheMetricRadiusShrinksWithDepthThroughTheFocalLength) {
  // Two laptop peaks 6 cells (48 px at 640 wide, stride 8) apart. At 0.5 m a 0.1 m radius is
  // 577.5 * 0.1 / 0.5 = 115 px: one object. At 2 m it is 29 px: two objects.
  configureTorchThreads(1);
  DetectorConfig c = toy::tinyDetectorConfig();
  c.inputWidth = 320;
  c.inputHeight = 240;
  c.scoreThreshold = 0.3;
  c.minDistanceM.fill(0);
  c.minDistanceM[4] = 0.1;  // laptop
  DetectorOutput out;
  out.heatmapLogits = torch::full({1, 6, 60, 80}, -10.0f);
  out.heatmapLogits[0][4][30][30] = 3.0f;
  out.heatmapLogits[0][4][30][36] = 2.0f;
  out.codes = torch::zeros({1, c.codeSize, 60, 80});
  out.segGlobalLogits = torch::full({1, 1, 240, 320}, 10.0f);
  out.segLocalLogits = torch::full({1, 1, 240, 320}, 10.0f);
  const cv::Size full(640, 480);
  EXPECT_EQ(decodeDetections(out, c, full, cv::Mat(full, CV_16UC1, cv::Scalar(500)), 577.5).size(), 1u);
  EXPECT_EQ(decodeDetections(out, c, full, cv::Mat(full, CV_16UC1, cv::Scalar(2000)), 577.5).size(), 2u);
  // No focal length, or no depth reading at the peak: the pixel rule alone.
  EXPECT_EQ(decodeDetections(out, c, full, cv::Mat(full, CV_16UC1, cv::Scalar(500)), 0).size(), 2u);
  EXPECT_EQ(decodeDetections(out, c, full, cv::Mat(full, CV_16UC1, cv::Scalar(0)), 577.5).size(), 2u);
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

namespace {
// Both networks (eval mode) on one random frame of c's input size give outputs of the same shapes.
void expectSameOutputShapes(DetectorNet& a, DetectorNet& b, const DetectorConfig& c) {
  a->eval();
  b->eval();
  auto color = torch::randn({1, 3, c.inputHeight, c.inputWidth}), depth = torch::randn({1, 2, c.inputHeight, c.inputWidth});
  auto outA = a->forward(color, depth), outB = b->forward(color, depth);
  EXPECT_EQ(outB.heatmapLogits.sizes(), outA.heatmapLogits.sizes());
  EXPECT_EQ(outB.codes.sizes(), outA.codes.sizes());
  EXPECT_EQ(outB.segGlobalLogits.sizes(), outA.segGlobalLogits.sizes());
  EXPECT_EQ(outB.segLocalLogits.sizes(), outA.segLocalLogits.sizes());
}
}  // namespace

TEST(DetectorNetwork, AFourthStageKeepsTheOutputShapesAndTheThreeStageNames) {
  configureTorchThreads(1);
  DetectorConfig c3 = toy::tinyDetectorConfig(), c4 = c3;
  c4.encoderStages = 4;
  torch::manual_seed(1);
  DetectorNet net3(c3), net4(c4);
  // Same output shapes: the heads run at stride 4 whatever the encoder's depth.
  expectSameOutputShapes(net3, net4, c3);
  // Every tensor of the 3-stage network exists with the same shape in the 4-stage one, so the
  // module names (and the shipped 3-stage weights) are unchanged by the option.
  auto p4 = net4->named_parameters(true);
  for (const auto& p : net3->named_parameters(true)) {
    ASSERT_TRUE(p4.contains(p.key())) << p.key();
    EXPECT_EQ(p4[p.key()].sizes(), p.value().sizes()) << p.key();
  }
  EXPECT_TRUE(p4.contains("rgb3a.conv.conv.weight"));
  EXPECT_TRUE(p4.contains("lateral3.conv.conv.weight"));
  EXPECT_GT(countParameters(*net4), countParameters(*net3));
}

// W-AdaIN as its header states it, written with libtorch's own var(): the block computes the
// variances its own (faster) way and must give the same answer.
TEST(DetectorNetwork, WAdaInFollowsItsFormula) {
  torch::manual_seed(4);
  WAdaIn block(3);
  {
    torch::NoGradGuard noGrad;
    for (auto& p : block->parameters()) p.copy_(0.3 * torch::randn_like(p));
  }
  auto rgb = torch::randn({2, 3, 7, 5}) * 2 + 1, depth = torch::rand({2, 3, 7, 5});
  const double eps = 1e-5;
  auto params = block->named_parameters(true);
  auto muD = depth.mean({2, 3}), logSigmaD = 0.5 * (depth.var({2, 3}, false) + eps).log();
  auto target = torch::linear(torch::cat({muD, logSigmaD}, 1), params["statsMap.weight"], params["statsMap.bias"]);
  auto mu = target.slice(1, 0, 3).view({2, 3, 1, 1}), sigma = target.slice(1, 3, 6).exp().view({2, 3, 1, 1});
  auto muR = rgb.mean({2, 3}, true), sigmaR = (rgb.var({2, 3}, false, true) + eps).sqrt();
  auto a = torch::sigmoid(params["alpha"]).view({1, 3, 1, 1});
  auto expected = (1 - a) * rgb + a * (sigma * (rgb - muR) / sigmaR + mu);
  EXPECT_LT((block->forward(rgb, depth) - expected).abs().max().item<double>(), 1e-5);
}

TEST(DetectorNetwork, ANarrowerDecoderKeepsTheOutputShapesAndCostsFewerFlops) {
  configureTorchThreads(1);
  DetectorConfig wide = toy::tinyDetectorConfig(), narrow = wide;
  narrow.decoderWidth = wide.resolvedDecoderWidth() / 2;
  torch::manual_seed(1);
  DetectorNet netWide(wide), netNarrow(narrow);
  expectSameOutputShapes(netWide, netNarrow, wide);
  EXPECT_EQ(netNarrow->named_parameters(true)["up2.conv.conv.weight"].size(0), narrow.decoderWidth);
  EXPECT_LT(measureDetectorFlops(netNarrow, narrow), measureDetectorFlops(netWide, wide));
}

// decoderFusionKernel 1 and separableHeads: the same outputs from fewer multiply-adds, with the
// layers they name (a 1x1 up1; a depthwise 3x3, one filter per channel, before 1x1 hidden layers).
TEST(DetectorNetwork, ALightDecoderKeepsTheOutputShapesAndCostsFewerFlops) {
  configureTorchThreads(1);
  DetectorConfig dense = toy::tinyDetectorConfig(), light = dense;
  light.decoderFusionKernel = 1;
  light.separableHeads = true;
  torch::manual_seed(1);
  DetectorNet netDense(dense), netLight(light);
  expectSameOutputShapes(netDense, netLight, dense);
  auto p = netLight->named_parameters(true);
  const int64_t D = dense.resolvedDecoderWidth();
  EXPECT_EQ(p["up1.conv.conv.weight"].sizes(), (std::vector<int64_t>{D, 12 * dense.baseWidth, 1, 1}));
  for (const std::string head : {"heat", "code"}) {
    EXPECT_EQ(p[head + "Depthwise.conv.weight"].sizes(), (std::vector<int64_t>{D, 1, 3, 3})) << head;
    EXPECT_EQ(p[head + "Hidden.conv.weight"].sizes(), (std::vector<int64_t>{D, D, 1, 1})) << head;
  }
  EXPECT_FALSE(netDense->named_parameters(true).contains("heatDepthwise.conv.weight"));
  // The counter must charge a depthwise 3x3 9 multiply-adds per output value, not 9 x D: the
  // saving is exactly the two hidden layers' and up1's.
  const int64_t pixels = int64_t(dense.outputWidth()) * dense.outputHeight();
  const int64_t saved = pixels * (2 * (D * D * 9 - (D * 9 + D * D)) + 12 * dense.baseWidth * D * 8);
  EXPECT_EQ(measureDetectorFlops(netDense, dense) - measureDetectorFlops(netLight, light), 2 * saved);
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

TEST(DetectorMasks, APeakOffTheForegroundSharesTheComponentAroundOrNextToIt) {
  cv::Mat fg(60, 140, CV_8UC1, cv::Scalar(0));
  // Two touching objects as one component: peak 0 on the left one; peak 1 sits in a hole (the
  // mask caught the right object's rim, not its middle).
  fg(cv::Rect(10, 10, 60, 30)).setTo(255);
  fg(cv::Rect(45, 18, 14, 14)).setTo(0);
  // Peak 2 lands 6 px below a component that also holds peak 3; peak 4 is 20 px from anything.
  fg(cv::Rect(90, 10, 40, 20)).setTo(255);
  const std::vector<cv::Point2d> peaks = {{20, 25}, {52, 25}, {110, 35}, {125, 20}, {100, 55}};
  cv::Mat labels = assignForegroundToPeaks(fg, peaks, 8.0);
  EXPECT_EQ(labels.at<int>(25, 12), 0);
  EXPECT_EQ(labels.at<int>(25, 65), 1);  // the rim right of the hole: nearer peak 1 than peak 0
  EXPECT_EQ(labels.at<int>(12, 52), 1);
  EXPECT_EQ(labels.at<int>(25, 52), -1);  // the hole itself stays background
  EXPECT_EQ(cv::countNonZero(labels == 1), cv::countNonZero(labels(cv::Rect(37, 10, 33, 30)) == 1));
  EXPECT_GT(cv::countNonZero(labels == 1), 0);
  EXPECT_EQ(labels.at<int>(28, 108), 2);  // the lower middle goes to the peak just below it
  EXPECT_EQ(labels.at<int>(15, 128), 3);
  EXPECT_EQ(cv::countNonZero(labels == 4), 0);
  EXPECT_EQ(cv::countNonZero(labels == 2) + cv::countNonZero(labels == 3), 40 * 20);
}

TEST(DetectorMasks, AWeakPeakOnAStrongPeaksObjectOfItsCategoryHandsItsPixelsOver) {
  cv::Mat fg(60, 120, CV_8UC1, cv::Scalar(0));
  fg(cv::Rect(10, 10, 40, 20)).setTo(255);  // strong peak 0 (category 1) and weak peak 1 (category 1)
  fg(cv::Rect(60, 10, 40, 20)).setTo(255);  // strong peak 2 (category 1) and weak peak 3 (category 4)
  fg(cv::Rect(10, 40, 10, 10)).setTo(255);  // weak peak 4 alone
  fg(cv::Rect(41, 31, 3, 3)).setTo(255);    // no peak, 6.1 px from weak peak 1: adopted, so handed to 0
  const std::vector<cv::Point2d> peaks = {{20, 20}, {40, 25}, {70, 20}, {90, 20}, {15, 45}};
  PeakStrength strength{{false, true, false, true, true}, {1, 1, 1, 4, 2}};
  cv::Mat labels = assignForegroundToPeaks(fg, peaks, 8.0, &strength);
  EXPECT_EQ(cv::countNonZero(labels == 1), 0);         // merged into peak 0
  EXPECT_EQ(cv::countNonZero(labels == 0), 40 * 20 + 9);
  EXPECT_EQ(labels.at<int>(25, 45), 0);
  EXPECT_EQ(labels.at<int>(32, 42), 0);                // the adopted fragment too
  EXPECT_EQ(labels.at<int>(20, 65), 2);                // another category's weak peak splits as usual
  EXPECT_EQ(labels.at<int>(20, 95), 3);
  EXPECT_EQ(cv::countNonZero(labels == 4), 100);       // alone: kept
  // Without strengths the weak peak 1 takes its half, as any peak.
  cv::Mat plain = assignForegroundToPeaks(fg, peaks, 8.0);
  EXPECT_GT(cv::countNonZero(plain == 1), 0);
  EXPECT_EQ(cv::countNonZero(plain == 3), cv::countNonZero(labels == 3));
}

TEST(DetectorConfig, RoundTripsAndRejectsTyposAndBadValues) {
  DetectorConfig c;
  c.baseWidth = 24;
  c.scoreThreshold = 0.25;
  c.weakScoreThreshold = 0.05;
  DetectorConfig back = detectorConfigFromJson(detectorConfigToJson(c), "test");
  EXPECT_EQ(back.baseWidth, 24);
  EXPECT_DOUBLE_EQ(back.scoreThreshold, 0.25);
  EXPECT_DOUBLE_EQ(back.weakScoreThreshold, 0.05);
  EXPECT_THROW(detectorConfigFromJson({{"weakScoreThreshold", 1.5}}, "x.json"), dtf::InputError);
  EXPECT_THROW(detectorConfigFromJson({{"baseWidht", 16}}, "x.json"), dtf::InputError);
  EXPECT_THROW(detectorConfigFromJson({{"baseWidth", 1.5}}, "x.json"), dtf::InputError);
  EXPECT_THROW(detectorConfigFromJson({{"inputWidth", 100}}, "x.json"), dtf::InputError);  // not a multiple of 8
  // 4 stages halve four times: 328 divides by 8, not by 16.
  EXPECT_NO_THROW(detectorConfigFromJson({{"inputWidth", 328}}, "x.json"));
  EXPECT_THROW(detectorConfigFromJson({{"inputWidth", 328}, {"encoderStages", 4}}, "x.json"), dtf::InputError);
  EXPECT_THROW(detectorConfigFromJson({{"encoderStages", 5}}, "x.json"), dtf::InputError);
  // A config from before the decoder width existed reads as detectors v1-v5's 4 x baseWidth,
  // and is written back with the width spelt out.
  DetectorConfig old = detectorConfigFromJson({{"baseWidth", 12}}, "x.json");
  EXPECT_EQ(old.decoderWidth, 48);
  EXPECT_EQ(detectorConfigToJson(old)["decoderWidth"], 48);
  EXPECT_EQ(detectorConfigFromJson({{"baseWidth", 12}, {"decoderWidth", 20}}, "x.json").decoderWidth, 20);
  EXPECT_THROW(detectorConfigFromJson({{"decoderWidth", -1}}, "x.json"), dtf::InputError);
  // The light decoder's two switches: absent, they are v1-v5's 3x3 merge and full 3x3 heads.
  EXPECT_EQ(old.decoderFusionKernel, 3);
  EXPECT_FALSE(old.separableHeads);
  c.decoderFusionKernel = 1;
  c.separableHeads = true;
  back = detectorConfigFromJson(detectorConfigToJson(c), "test");
  EXPECT_EQ(back.decoderFusionKernel, 1);
  EXPECT_TRUE(back.separableHeads);
  c = DetectorConfig{};
  for (int k : {0, 2, 5})
    EXPECT_THROW(detectorConfigFromJson({{"decoderFusionKernel", k}}, "x.json"), dtf::InputError) << k;
  EXPECT_THROW(detectorConfigFromJson({{"separableHeads", 1}}, "x.json"), dtf::InputError);
  EXPECT_THROW(detectorConfigFromJson({{"separableHeads", "yes"}}, "x.json"), dtf::InputError);
  c.encoderStages = 4;
  EXPECT_EQ(detectorConfigFromJson(detectorConfigToJson(c), "test").encoderStages, 4);
  EXPECT_EQ(DetectorConfig{}.encoderStages, 3);  // the configs of detectors v1-v4 name no stage count
  // minDistanceM: one number for all categories, or an object by category (others stay 0).
  EXPECT_EQ(detectorConfigFromJson({{"minDistanceM", 0.05}}, "x.json").minDistanceM[2], 0.05);
  DetectorConfig m = detectorConfigFromJson({{"minDistanceM", {{"laptop", 0.2}, {"can", 0.06}}}}, "x.json");
  EXPECT_EQ(m.minDistanceM[4], 0.2);
  EXPECT_EQ(m.minDistanceM[3], 0.06);
  EXPECT_EQ(m.minDistanceM[0], 0.0);
  EXPECT_EQ(detectorConfigFromJson(detectorConfigToJson(m), "test").minDistanceM, m.minDistanceM);
  EXPECT_THROW(detectorConfigFromJson({{"minDistanceM", {{"teapot", 0.1}}}}, "x.json"), dtf::InputError);
  EXPECT_THROW(detectorConfigFromJson({{"minDistanceM", {{"mug", -1}}}}, "x.json"), dtf::InputError);
  EXPECT_THROW(detectorConfigFromJson({{"minDistanceM", "far"}}, "x.json"), dtf::InputError);
  try {
    detectorConfigFromJson({{"scoreThreshold", 2}}, "x.json");
    FAIL();
  } catch (const dtf::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scoreThreshold"), std::string::npos);
  }
}
