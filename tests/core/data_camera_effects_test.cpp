// The camera effects: the default is the identity, each effect does what it says (exposure
// brightens, blur smooths, noise has the asked spread, JPEG changes little), the result is the
// same for the same seed, and the sampled effects range from dim to over-exposed.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "core/data/camera_effects.h"

namespace dtf {
namespace {

cv::Mat randomImage(std::uint64_t seed) {
  cv::Mat image(120, 160, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(image, cv::RNG::UNIFORM, 20, 200);
  return image;
}

TEST(CameraEffects, DefaultIsTheIdentity) {
  const cv::Mat in = randomImage(1);
  const CameraEffects none;
  EXPECT_TRUE(none.isIdentity());
  EXPECT_EQ(cv::norm(applyCameraEffects(in, none, 7), in, cv::NORM_INF), 0);
}

TEST(CameraEffects, ExposureAndWhiteBalanceScaleTheChannels) {
  const cv::Mat in(40, 40, CV_8UC3, cv::Scalar(40, 60, 80));
  CameraEffects e;
  e.exposureGain = 2.0;
  e.whiteBalance = {1.0, 1.0, 0.5};
  const cv::Scalar mean = cv::mean(applyCameraEffects(in, e, 1));
  EXPECT_NEAR(mean[0], 80, 0.5);
  EXPECT_NEAR(mean[1], 120, 0.5);
  EXPECT_NEAR(mean[2], 80, 0.5);
  e.exposureGain = 10.0;  // over-exposed: saturates
  EXPECT_EQ(cv::mean(applyCameraEffects(in, e, 1))[1], 255);
}

TEST(CameraEffects, AutoExposureMetersDarkAndBrightScenesToTheTarget) {
  CameraEffects e;
  e.autoExposureMean = 110;
  for (const double grey : {20.0, 200.0}) {
    const cv::Mat in(40, 40, CV_8UC3, cv::Scalar::all(grey));
    const cv::Scalar mean = cv::mean(applyCameraEffects(in, e, 1));
    EXPECT_NEAR(mean[1], 110, 0.6) << "scene grey " << grey;
  }
  e.exposureGain = 1.5;  // the metering's error on top
  EXPECT_NEAR(cv::mean(applyCameraEffects(cv::Mat(40, 40, CV_8UC3, cv::Scalar::all(50)), e, 1))[1], 165, 0.6);
  const cv::Mat black(40, 40, CV_8UC3, cv::Scalar::all(0));  // nothing to meter: stays black
  EXPECT_EQ(cv::norm(applyCameraEffects(black, e, 1), cv::NORM_INF), 0);
}

TEST(CameraEffects, BlurSmoothsAndVignettingDarkensTheCorners) {
  const cv::Mat in = randomImage(2);
  auto roughness = [](const cv::Mat& m) {
    cv::Mat dx;
    cv::Sobel(m, dx, CV_32F, 1, 0);
    return cv::norm(dx, cv::NORM_L1) / dx.total();
  };
  CameraEffects defocus;
  defocus.defocusSigmaPx = 1.5;
  EXPECT_LT(roughness(applyCameraEffects(in, defocus, 1)), 0.5 * roughness(in));
  CameraEffects motion;
  motion.motionLengthPx = 6;
  motion.motionAngleRad = 0;  // horizontal: smooths along rows
  EXPECT_LT(roughness(applyCameraEffects(in, motion, 1)), 0.5 * roughness(in));
  const cv::Mat flat(100, 100, CV_8UC3, cv::Scalar(200, 200, 200));
  CameraEffects vignette;
  vignette.vignetting = 0.4;
  const cv::Mat v = applyCameraEffects(flat, vignette, 1);
  EXPECT_NEAR(v.at<cv::Vec3b>(0, 0)[1], 120, 1);
  EXPECT_NEAR(v.at<cv::Vec3b>(50, 50)[1], 200, 1);
}

TEST(CameraEffects, NoiseHasTheAskedSpreadAndFollowsTheSeed) {
  const cv::Mat flat(200, 200, CV_8UC3, cv::Scalar(100, 100, 100));
  CameraEffects e;
  e.readNoise = 3.0;
  e.shotNoise = 0.16;  // variance 9 + 16 = 25 at grey level 100
  const cv::Mat a = applyCameraEffects(flat, e, 5);
  cv::Scalar mean, sd;
  cv::meanStdDev(a.reshape(1), mean, sd);
  EXPECT_NEAR(mean[0], 100, 0.2);
  EXPECT_NEAR(sd[0], 5.0, 0.2);
  EXPECT_EQ(cv::norm(a, applyCameraEffects(flat, e, 5), cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(a, applyCameraEffects(flat, e, 6), cv::NORM_INF), 0);
}

TEST(CameraEffects, JpegAndChromaticShiftChangeLittle) {
  cv::Mat in(120, 160, CV_8UC3, cv::Scalar(90, 120, 150));
  cv::rectangle(in, cv::Rect(40, 30, 60, 50), cv::Scalar(220, 30, 40), cv::FILLED);
  CameraEffects jpeg;
  jpeg.jpegQuality = 40;
  const cv::Mat j = applyCameraEffects(in, jpeg, 1);
  EXPECT_GT(cv::norm(j, in, cv::NORM_INF), 0);
  EXPECT_LT(cv::norm(j, in, cv::NORM_L1) / in.total() / 3, 6.0);
  CameraEffects shift;
  shift.chromaticShiftPx = 1.0;
  const cv::Mat s = applyCameraEffects(in, shift, 1);
  EXPECT_EQ(cv::norm(s.row(60).colRange(70, 71), in.row(60).colRange(70, 71), cv::NORM_INF), 0);  // the centre stays
  EXPECT_GT(cv::norm(s, in, cv::NORM_INF), 50);  // the rectangle's edges part in red and blue
  jpeg.jpegQuality = 101;
  EXPECT_THROW(applyCameraEffects(in, jpeg, 1), std::invalid_argument);
}

TEST(CameraEffects, SampledEffectsRangeFromDimToOverExposed) {
  Rng rng(3);
  double lowest = 10, highest = 0, lowestTarget = 1e9, highestTarget = 0;
  int jpeg = 0, blurred = 0;
  for (int i = 0; i < 400; ++i) {
    const CameraEffects e = sampleCameraEffects(rng);
    lowest = std::min(lowest, e.exposureGain);
    highest = std::max(highest, e.exposureGain);
    lowestTarget = std::min(lowestTarget, e.autoExposureMean);
    highestTarget = std::max(highestTarget, e.autoExposureMean);
    jpeg += e.jpegQuality > 0;
    blurred += e.defocusSigmaPx > 0;
    EXPECT_FALSE(e.isIdentity());
    EXPECT_GE(e.jpegQuality, 0);
    EXPECT_LE(e.jpegQuality, 95);
  }
  EXPECT_LT(lowest, 0.65);  // the metering error of the auto exposure
  EXPECT_GT(highest, 1.5);
  EXPECT_GE(lowestTarget, 85.0);
  EXPECT_LE(highestTarget, 145.0);
  EXPECT_NEAR(jpeg / 400.0, 0.6, 0.08);
  EXPECT_NEAR(blurred / 400.0, 0.5, 0.08);
  Rng a(9), b(9);
  const CameraEffects ea = sampleCameraEffects(a), eb = sampleCameraEffects(b);
  EXPECT_EQ(ea.exposureGain, eb.exposureGain);
  EXPECT_EQ(ea.jpegQuality, eb.jpegQuality);
}

}  // namespace
}  // namespace dtf
