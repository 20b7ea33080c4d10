// The depth statistics on a synthetic depth image whose holes, steps, flying pixel, range and
// noise are known: a near left half (1 m, +-1 mm checker noise) and a far right half (1.6 m),
// a 3 px hole strip on the step in the top half, a flying pixel on it in the bottom half, a small
// and a large isolated hole.
#include <gtest/gtest.h>

#include <stdexcept>

#include "core/eval/depth_statistics.h"

namespace dtf {
namespace {

cv::Mat knownDepth() {
  cv::Mat d(480, 640, CV_16U);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) d.at<std::uint16_t>(v, u) = u < 320 ? ((u + v) % 2 ? 1001 : 999) : 1600;
  d(cv::Rect(320, 0, 3, 240)).setTo(0);    // 720 holes on the step
  d.at<std::uint16_t>(300, 320) = 1300;     // flying: between 1000 and 1600
  d(cv::Rect(100, 100, 4, 4)).setTo(0);    // a small blob (16 px)
  d(cv::Rect(100, 400, 20, 20)).setTo(0);  // a large one (400 px)
  return d;
}

TEST(DepthStatistics, CountsKnownHolesStepsAndFlyingPixels) {
  const CameraIntrinsics k = CameraIntrinsics::real275();
  const DepthCounts c = countDepth(knownDepth(), k);
  EXPECT_EQ(c.pixels, 640u * 480u);
  EXPECT_EQ(c.holes, 720u + 16u + 400u);
  EXPECT_EQ(c.holesInSmallBlobs, 16u);
  EXPECT_EQ(c.flying, 1u);
  EXPECT_EQ(c.nearStepHoles, 720u);
  // Rows 0-241 (the strip's step spans columns 319-323, 2 px around): columns 317-325; below,
  // the step 319-320 gives 317-322, and rows 298-302 reach 323 around the flying pixel's step.
  EXPECT_EQ(c.nearStep, 242u * 9u + 238u * 6u + 5u);
  const DepthStatistics s = summarizeDepth(c);
  EXPECT_DOUBLE_EQ(s.holeFraction, 1136.0 / (640 * 480));
  EXPECT_DOUBLE_EQ(s.nearStepHoleFraction, 720.0 / c.nearStep);
  EXPECT_DOUBLE_EQ(s.smallBlobHoleFraction, 16.0 / 1136);
  EXPECT_DOUBLE_EQ(s.flyingFraction, 1.0 / (640 * 480 - 1136));
  EXPECT_DOUBLE_EQ(s.p5M, 0.999);
  EXPECT_DOUBLE_EQ(s.p50M, 1.001);
  EXPECT_DOUBLE_EQ(s.p95M, 1.6);
  // Only the left half's whole patches (1 m) qualify: the far half is beyond 1.5 m. The checker
  // is +-1 mm off the fitted plane.
  EXPECT_NEAR(s.planeNoiseMm, 1.0, 0.01);
  EXPECT_EQ(s.planePatches, 45u * 68u - 1u - 12u);  // 45 patch columns x 68 rows, less the 1 + 12 with holes
}

TEST(DepthStatistics, PoolsFramesAndRejectsOtherImageTypes) {
  const CameraIntrinsics k = CameraIntrinsics::real275();
  DepthCounts total;
  total.add(countDepth(knownDepth(), k));
  total.add(countDepth(cv::Mat(480, 640, CV_16U, cv::Scalar(0)), k));
  const DepthStatistics s = summarizeDepth(total);
  EXPECT_EQ(s.pixels, 2u * 640u * 480u);
  EXPECT_DOUBLE_EQ(s.holeFraction, (1136.0 + 640 * 480) / (2 * 640 * 480));
  EXPECT_DOUBLE_EQ(s.smallBlobHoleFraction, 16.0 / (1136 + 640 * 480));
  const DepthStatistics none = summarizeDepth(countDepth(cv::Mat(10, 10, CV_16U, cv::Scalar(0)), k));
  EXPECT_EQ(none.p50M, 0.0);
  EXPECT_EQ(none.planePatches, 0u);
  EXPECT_THROW(countDepth(cv::Mat(10, 10, CV_32F, cv::Scalar(1)), k), std::invalid_argument);
}

}  // namespace
}  // namespace dtf
