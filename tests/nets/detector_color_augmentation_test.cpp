// The detector's colour augmentations (DetectorConfig contrastJitter .. colorNoiseSigma): each
// does what it says, all are deterministic per generator, and with every one off they draw
// nothing, so an older config's batches (and so its training) are what they were.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <random>

#include "nets/detector/dataset.h"

namespace dtf::nets {
namespace {

DetectorFrame colourfulFrame(const DetectorConfig& c) {
  DetectorFrame f;
  f.fullSize = cv::Size(c.inputWidth, c.inputHeight);
  f.colorBgr = cv::Mat(f.fullSize, CV_8UC3);
  cv::RNG pixels(5);  // the same image every call
  pixels.fill(f.colorBgr, cv::RNG::UNIFORM, cv::Scalar::all(20), cv::Scalar::all(235));
  f.depthMm = cv::Mat(f.fullSize, CV_16UC1, cv::Scalar(800));
  f.foreground = cv::Mat::zeros(f.fullSize, CV_8UC1);
  return f;
}

DetectorConfig smallConfig() {
  DetectorConfig c;
  c.inputWidth = 64;
  c.inputHeight = 48;
  c.colorJitter = 0.15;
  return c;
}

torch::Tensor batchColor(const DetectorConfig& c, std::mt19937& rng) {
  const DetectorFrame f = colourfulFrame(c);
  return makeDetectorBatch({&f}, c, &rng, torch::kCPU).color[0];
}

}  // namespace

TEST(DetectorColorAugmentation, OffDrawsNothingBeyondTheJitter) {
  const DetectorConfig c = smallConfig();
  std::mt19937 used(7), reference(7);
  batchColor(c, used);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  for (int k = 0; k < 6; ++k) unit(reference);  // the jitter's six draws per image
  EXPECT_EQ(used(), reference());
}

TEST(DetectorColorAugmentation, GreyGivesEqualChannels) {
  DetectorConfig c = smallConfig();
  c.greyProbability = 1.0;
  std::mt19937 rng(3);
  const torch::Tensor x = batchColor(c, rng);
  EXPECT_TRUE(torch::allclose(x[0], x[1]));
  EXPECT_TRUE(torch::allclose(x[1], x[2]));
  EXPECT_GT(x.std().item<float>(), 0.1f);  // still an image, not a constant
}

TEST(DetectorColorAugmentation, DropoutLeavesMidGrey) {
  DetectorConfig c = smallConfig();
  c.colorDropoutProbability = 1.0;
  std::mt19937 rng(3);
  const torch::Tensor x = batchColor(c, rng);
  EXPECT_LT(x.abs().max().item<float>(), 1e-6f);  // 0.5 in 0..1 is 0 after normalisation
}

TEST(DetectorColorAugmentation, DeterministicPerGeneratorAndNoiseChangesPixels) {
  DetectorConfig c = smallConfig();
  c.contrastJitter = 0.3;
  c.saturationJitter = 0.3;
  c.colorNoiseSigma = 0.05;
  std::mt19937 a(11), b(11), other(12);
  const torch::Tensor xa = batchColor(c, a), xb = batchColor(c, b), xo = batchColor(c, other);
  EXPECT_TRUE(torch::equal(xa, xb));
  EXPECT_FALSE(torch::equal(xa, xo));
  DetectorConfig plain = smallConfig();
  std::mt19937 p(11);
  EXPECT_FALSE(torch::allclose(xa, batchColor(plain, p)));
}

}  // namespace dtf::nets
