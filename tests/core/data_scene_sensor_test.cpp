// The sensor styles on synthetic images: clean only rounds to millimetres; real adds noise whose
// spread follows the written model and grows with distance, loses depth on dark surfaces, at
// grazing angles and behind steps, and is the same for the same seed.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/common/error.h"
#include "core/data/sensor_model.h"

namespace dtf {
namespace {

SceneFrameImages flatWall(float zM, const cv::Scalar& color = cv::Scalar(160, 160, 160)) {
  SceneFrameImages f;
  f.colorBgr = cv::Mat(480, 640, CV_8UC3, color);
  f.depthM = cv::Mat(480, 640, CV_32F, cv::Scalar(zM));
  f.instanceId = cv::Mat(480, 640, CV_8U, cv::Scalar(255));
  return f;
}

// Mean and standard deviation (mm) of the valid depth readings and the fraction that is valid.
void stats(const cv::Mat& depthMm, double* mean, double* sd, double* valid) {
  double s = 0, s2 = 0;
  int n = 0;
  for (int v = 0; v < depthMm.rows; ++v)
    for (int u = 0; u < depthMm.cols; ++u) {
      const int d = depthMm.at<std::uint16_t>(v, u);
      if (!d) continue;
      s += d;
      s2 += double(d) * d;
      ++n;
    }
  *mean = s / std::max(1, n);
  *sd = std::sqrt(std::max(0.0, s2 / std::max(1, n) - *mean * *mean));
  *valid = double(n) / depthMm.total();
}

TEST(SceneSensor, CleanRoundsToMillimetres) {
  SceneFrameImages f = flatWall(0.8234f);
  f.depthM.at<float>(0, 0) = 0.0f;
  const SensorImages s = applyCleanSensor(f);
  EXPECT_EQ(s.depthMm.at<std::uint16_t>(1, 1), 823);
  EXPECT_EQ(s.depthMm.at<std::uint16_t>(0, 0), 0);
  EXPECT_EQ(cv::norm(s.colorBgr, f.colorBgr, cv::NORM_INF), 0);
}

TEST(SceneSensor, RealNoiseFollowsTheModelAndGrowsWithDistance) {
  const CameraIntrinsics k = CameraIntrinsics::real275();
  double previous = 0;
  for (float z : {0.5f, 1.0f, 2.0f}) {
    const SensorImages s = applyRealSensor(flatWall(z), k, 9);
    double mean, sd, valid;
    stats(s.depthMm, &mean, &sd, &valid);
    // Disparity steps (1/8 px) and mm rounding add their own spread on top of the model's sigma.
    const double fb = k.fx * 0.075, step = z * z / fb * 0.125 * 1000.0;
    const double expected = std::sqrt(std::pow(axialNoiseSigmaM(z, 0) * 1000.0, 2) + step * step / 12 + 1.0 / 12);
    EXPECT_NEAR(mean, z * 1000.0, 0.2 * expected + 0.5) << z;
    EXPECT_NEAR(sd, expected, 0.25 * expected) << z;
    EXPECT_GT(sd, previous);
    EXPECT_GT(valid, 0.9);  // only dropout blobs on a bright, frontal wall
    previous = sd;
  }
}

TEST(SceneSensor, RealLosesDepthOnDarkSurfacesGrazingAnglesAndSteps) {
  const CameraIntrinsics k = CameraIntrinsics::real275();
  double mean, sd, valid;
  stats(applyRealSensor(flatWall(0.8f, cv::Scalar(8, 8, 8)), k, 4).depthMm, &mean, &sd, &valid);
  EXPECT_LT(valid, 0.05);

  // A plane z = z0 + tan(80 deg) y: the incidence angle grows from ~58 degrees at the top rows
  // to 90 at its horizon. Readings survive where it is small and vanish where it is grazing.
  const double z0 = 1.0, slope = std::tan(80.0 * M_PI / 180.0);
  SceneFrameImages plane = flatWall(0.0f);
  const Eigen::Vector3d n = Eigen::Vector3d(0, -slope, 1).normalized();
  std::vector<double> rowAngle(480, 90.0);
  for (int v = 0; v < 480; ++v) {
    const double denominator = 1.0 - slope * (v - k.cy) / k.fy;
    if (denominator <= 0.05) continue;
    for (int u = 0; u < 640; ++u) {
      const double z = z0 / (1.0 - slope * (v - k.cy) / k.fy);
      plane.depthM.at<float>(v, u) = static_cast<float>(z);
    }
    const Eigen::Vector3d ray = k.backProject(k.cx, v, 1.0).normalized();
    rowAngle[v] = std::acos(std::fabs(n.dot(ray))) * 180.0 / M_PI;
  }
  const SensorImages ps = applyRealSensor(plane, k, 4);
  int lowTotal = 0, lowValid = 0, highTotal = 0, highValid = 0;
  for (int v = 0; v < 480; ++v) {
    const float z = plane.depthM.at<float>(v, 320);
    if (z <= 0.3f || z >= 3.5f) continue;
    for (int u = 220; u < 420; ++u) {
      const bool valid = ps.depthMm.at<std::uint16_t>(v, u) != 0;
      if (rowAngle[v] < 65) lowTotal++, lowValid += valid;
      if (rowAngle[v] > 85) highTotal++, highValid += valid;
    }
  }
  ASSERT_GT(lowTotal, 1000);
  ASSERT_GT(highTotal, 1000);
  EXPECT_GT(double(lowValid) / lowTotal, 0.9);
  EXPECT_LT(double(highValid) / highTotal, 0.05);

  // A near box in front of a far wall: the strip right of its edge is in the projector's shadow.
  SceneFrameImages step = flatWall(1.2f);
  step.depthM(cv::Rect(200, 100, 200, 200)).setTo(0.6f);
  const SensorImages s = applyRealSensor(step, k, 4);
  const int shadowWidth = static_cast<int>(k.fx * 0.075 * (1 / 0.6 - 1 / 1.2));  // ~37 px
  int missing = 0, total = 0;
  for (int v = 120; v < 280; ++v)
    for (int u = 404; u < 400 + shadowWidth - 4; ++u, ++total) missing += s.depthMm.at<std::uint16_t>(v, u) == 0;
  EXPECT_GT(missing, 0.9 * total);
}

TEST(SceneSensor, RealIsDeterministicPerSeed) {
  const CameraIntrinsics k = CameraIntrinsics::camera25();
  SceneFrameImages f = flatWall(0.9f);
  f.depthM(cv::Rect(300, 200, 50, 50)).setTo(0.7f);
  const SensorImages a = applyRealSensor(f, k, 17), b = applyRealSensor(f, k, 17), c = applyRealSensor(f, k, 18);
  EXPECT_EQ(cv::norm(a.depthMm, b.depthMm, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(a.colorBgr, b.colorBgr, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(a.depthMm, c.depthMm, cv::NORM_L1), 0);
  EXPECT_THROW(parseSensorStyle("noisy", "--style"), InputError);
}

}  // namespace
}  // namespace dtf
