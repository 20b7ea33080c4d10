// Oriented boxes: the exact intersection volume against hand values and a Monte-Carlo estimate,
// and the IoU modes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "core/geometry/box_corners.h"
#include "core/geometry/box_intersection_volume.h"
#include "core/geometry/box_iou.h"
#include "core/geometry/symmetric_box_iou.h"

namespace dtf {
namespace {

ObjectPose box(Eigen::Vector3d t, Eigen::Vector3d size, Eigen::Matrix3d R = Eigen::Matrix3d::Identity()) {
  ObjectPose p;
  p.R = R;
  p.t = t;
  p.size = size;
  return p;
}

bool inside(const ObjectPose& b, const Eigen::Vector3d& x) {
  return ((b.R.transpose() * (x - b.t)).cwiseAbs().array() <= (b.size / 2).array()).all();
}

TEST(GeometryBox, CornersInNocsOrder) {
  const auto c = boxCorners(box({1, 2, 3}, {2, 4, 6}));
  EXPECT_EQ(c.col(0), Eigen::Vector3d(2, 4, 6));
  EXPECT_EQ(c.col(1), Eigen::Vector3d(2, 4, 0));
  EXPECT_EQ(c.col(2), Eigen::Vector3d(0, 4, 6));
  EXPECT_EQ(c.col(7), Eigen::Vector3d(0, 0, 0));
}

TEST(GeometryBox, IntersectionVolumeHandCases) {
  const ObjectPose a = box({0, 0, 0}, {1, 2, 3});
  EXPECT_NEAR(boxIntersectionVolume(a, a), 6, 1e-12);               // coincident faces everywhere
  EXPECT_NEAR(boxIntersectionVolume(a, box({0.5, 0, 0}, {1, 2, 3})), 3, 1e-12);
  EXPECT_NEAR(boxIntersectionVolume(a, box({0.5, 1, 1.5}, {1, 2, 3})), 0.75, 1e-12);
  EXPECT_EQ(boxIntersectionVolume(a, box({5, 0, 0}, {1, 2, 3})), 0);
  EXPECT_NEAR(boxIntersectionVolume(a, box({1, 0, 0}, {1, 2, 3})), 0, 1e-12);  // touching
  EXPECT_NEAR(boxIntersectionVolume(a, box({0, 0, 0}, {0.5, 0.5, 0.5})), 0.125, 1e-12);  // contained
  // A unit cube and itself turned 45 degrees about z: octagon 2 (sqrt 2 - 1) times height 1.
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(boxIntersectionVolume(box({0, 0, 0}, {1, 1, 1}), box({0, 0, 0}, {1, 1, 1}, rz)), 2 * (std::sqrt(2.0) - 1), 1e-12);
}

TEST(GeometryBox, IntersectionVolumeMatchesMonteCarlo) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 10; ++trial) {
    const ObjectPose a = box({u(rng) * 0.2, u(rng) * 0.2, u(rng) * 0.2}, {0.8 + 0.3 * u(rng), 0.6 + 0.2 * u(rng), 0.7},
                             Eigen::Quaterniond::UnitRandom().toRotationMatrix());
    const ObjectPose b = box({u(rng) * 0.3, u(rng) * 0.3, u(rng) * 0.3}, {0.5, 0.9 + 0.2 * u(rng), 0.6},
                             Eigen::Quaterniond::UnitRandom().toRotationMatrix());
    // Sample a's box uniformly; the fraction inside b estimates intersection / volume(a).
    const int n = 200000;
    int hits = 0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d local(u(rng) * a.size.x() / 2, u(rng) * a.size.y() / 2, u(rng) * a.size.z() / 2);
      hits += inside(b, a.R * local + a.t);
    }
    const double estimate = a.size.prod() * hits / n;
    // Binomial standard error of the estimate, times 5.
    const double p = double(hits) / n, tolerance = 5 * a.size.prod() * std::sqrt(p * (1 - p) / n) + 1e-9;
    EXPECT_NEAR(boxIntersectionVolume(a, b), estimate, tolerance) << trial;
    EXPECT_NEAR(boxIntersectionVolume(a, b), boxIntersectionVolume(b, a), 1e-12);
  }
}

TEST(GeometryBox, IouModesAgreeOnAxisAlignedButNotNocs) {
  const ObjectPose a = box({0, 0, 1}, {0.2, 0.2, 0.2}), b = box({0.1, 0, 1}, {0.2, 0.2, 0.2});
  EXPECT_NEAR(boxIou3d(a, b, IouMode::Exact), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(boxIou3d(a, b, IouMode::Aabb), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(boxIou3d(a, a, IouMode::Nocs), 1.0);
  EXPECT_EQ(iouModeFromName("aabb"), IouMode::Aabb);
  EXPECT_FALSE(iouModeFromName("AABB").has_value());
}

TEST(GeometryBox, SymmetricIouTriesRotationsAboutY) {
  const ObjectPose truth = box({0, 0, 1}, {0.1, 0.3, 0.05});
  ObjectPose turned = truth;
  turned.R = rotationAboutY(M_PI / 2);  // x and z extents swapped: a worse box unless symmetric
  EXPECT_LT(symmetricBoxIou3d(turned, truth, false, IouMode::Exact), 0.6);
  EXPECT_NEAR(symmetricBoxIou3d(turned, truth, true, IouMode::Exact), 1, 1e-12);
}

}  // namespace
}  // namespace dtf
