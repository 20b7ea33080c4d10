// Back-projection and projection, similarity fits (Umeyama + RANSAC), pose from a NOCS map, and
// pose errors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/geometry/depth_back_projection.h"
#include "core/geometry/object_pose.h"
#include "core/geometry/pose_error.h"
#include "core/geometry/pose_from_nocs.h"
#include "core/geometry/project_points.h"
#include "core/geometry/similarity_ransac.h"

namespace dtf {
namespace {

TEST(GeometryBackProjection, KnownPixelsBothDepthTypesAndMask) {
  const CameraIntrinsics cam{500, 400, 2, 1, 4, 3};
  cv::Mat mm(3, 4, CV_16UC1, cv::Scalar(0));
  mm.at<uint16_t>(2, 3) = 1500;  // (u, v) = (3, 2) at 1.5 m: x = (3-2)*1.5/500, y = (2-1)*1.5/400
  mm.at<uint16_t>(0, 0) = 1000;
  std::vector<Eigen::Vector2i> pixels;
  auto pts = backProjectDepth(mm, cam, cv::Mat(), &pixels);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pixels[1], Eigen::Vector2i(3, 2));
  EXPECT_NEAR(pts[1].x(), 1.5f / 500, 1e-7);
  EXPECT_NEAR(pts[1].y(), 1.5f / 400, 1e-7);
  EXPECT_NEAR(pts[1].z(), 1.5f, 1e-7);
  EXPECT_NEAR(pts[0].x(), -2.0f / 500, 1e-7);  // left of and above the principal point: negative
  EXPECT_NEAR(pts[0].y(), -1.0f / 400, 1e-7);
  cv::Mat metres;
  mm.convertTo(metres, CV_32FC1, 1e-3);
  metres.at<float>(1, 1) = std::nanf("");
  cv::Mat mask(3, 4, CV_8UC1, cv::Scalar(0));
  mask.at<uint8_t>(2, 3) = 1;
  mask.at<uint8_t>(1, 1) = 1;
  pts = backProjectDepth(metres, cam, mask);
  ASSERT_EQ(pts.size(), 1u);  // the NaN pixel is no reading
  EXPECT_NEAR(pts[0].z(), 1.5f, 1e-6);
  const auto uv = projectPoints(pts, cam);
  EXPECT_NEAR(uv[0].x(), 3, 1e-4);
  EXPECT_NEAR(uv[0].y(), 2, 1e-4);
  EXPECT_THROW(backProjectDepth(cv::Mat(3, 4, CV_8UC1), cam), std::invalid_argument);
}

TEST(GeometryPose, SimilarityTransformUsesDiagonalScale) {
  ObjectPose p;
  p.R = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  p.t = {0.1, 0.2, 0.7};
  p.size = {0.3, 0.4, 1.2};  // diagonal 1.3
  const Eigen::Matrix4d m = similarityTransform(p);
  EXPECT_NEAR(std::cbrt(m.topLeftCorner<3, 3>().determinant()), 1.3, 1e-12);
  const ObjectPose back = poseFromSimilarity(m, p.size / 1.3);
  EXPECT_TRUE(back.R.isApprox(p.R));
  EXPECT_TRUE(back.size.isApprox(p.size));
}

struct Correspondences {
  std::vector<Eigen::Vector3d> nocs, camera;
};

// Points inside a canonical box of extents e (diagonal 1), mapped by scale s, R, t; a fraction
// of them replaced by outliers.
Correspondences makeCorrespondences(const Eigen::Vector3d& e, double s, const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                                    int n, double outlierFraction) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Correspondences c;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p(u(rng) * e.x(), u(rng) * e.y(), u(rng) * e.z());
    if (i < 4) p = (Eigen::Vector3d(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i == 3 ? 0.5 : -0.5)).cwiseProduct(e);
    c.nocs.push_back(p);
    Eigen::Vector3d q = s * R * p + t;
    if (i >= 4 && i < 4 + outlierFraction * n) q += Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.2;
    c.camera.push_back(q);
  }
  return c;
}

TEST(GeometrySimilarity, RansacRecoversPoseDespiteOutliers) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -1, 0.2).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.05, -0.1, 0.8), e = Eigen::Vector3d(0.6, 0.5, 0.62).normalized();
  const Correspondences c = makeCorrespondences(e, 0.25, R, t, 400, 0.3);
  // Plain least squares is pulled off by the outliers; RANSAC is not.
  const SimilarityFit ls = fitSimilarity(c.nocs, c.camera);
  EXPECT_GT(std::abs(ls.scale - 0.25), 1e-3);
  const SimilarityFit fit = fitSimilarityRansac(c.nocs, c.camera, {0.005, 200, 1});
  ASSERT_TRUE(fit.valid());
  EXPECT_NEAR(fit.scale, 0.25, 1e-9);
  EXPECT_LT(rotationErrorDeg(fit.R, R, false), 1e-6);
  EXPECT_LT(translationErrorCm(fit.t, t), 1e-6);
  EXPECT_GE(fit.inlierCount, 280);
  // Seeded: the same answer again.
  const SimilarityFit again = fitSimilarityRansac(c.nocs, c.camera, {0.005, 200, 1});
  EXPECT_EQ(again.inliers, fit.inliers);

  const auto pose = poseFromNocs(c.nocs, c.camera, {0.005, 200, 1});
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->pose.size.norm(), 0.25, 1e-9);
  // The four exact box corners (inliers) make the observed extents the true ones.
  EXPECT_TRUE(pose->pose.size.isApprox(0.25 * e, 1e-9));
  EXPECT_FALSE(fitSimilarityRansac({c.nocs.begin(), c.nocs.begin() + 3}, {c.camera.begin(), c.camera.begin() + 3}).valid());
}

TEST(GeometryPoseError, RotationAndTranslation) {
  const Eigen::Matrix3d a = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d b = a * Eigen::AngleAxisd(25 * M_PI / 180, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  EXPECT_NEAR(rotationErrorDeg(a, b, false), 25, 1e-9);
  EXPECT_NEAR(rotationErrorDeg(3.0 * a, 0.5 * b, false), 25, 1e-9);  // scale divided out
  EXPECT_EQ(rotationErrorDeg(a, a, false), 0);                      // clamped, never NaN
  // Symmetric: a turn about the object's own y is free, a tilt of y is not.
  const Eigen::Matrix3d spun = a * Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_NEAR(rotationErrorDeg(a, spun, true), 0, 1e-6);
  const Eigen::Matrix3d tilted = a * Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(rotationErrorDeg(a, tilted, true), 10, 1e-9);
  EXPECT_NEAR(translationErrorCm({0, 0, 1}, {0.03, 0.04, 1}), 5, 1e-12);
}

}  // namespace
}  // namespace dtf
