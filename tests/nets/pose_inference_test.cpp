// Inference-time behaviour of the pose regression: each object's random draws depend on its own
// points only, and several subsets' estimates combine robustly (nets/pose/inference.h).
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "nets/pose/batch.h"
#include "nets/pose/config.h"
#include "nets/pose/inference.h"
#include "nets/pose/network.h"

using namespace dtf;
using namespace dtf::nets;

namespace {
PoseNetwork makeNetwork() {
  torch::manual_seed(5);
  PoseConfig c = readPoseConfig(std::filesystem::path(DTF_SOURCE_DIR) / "assets/pose/tiny.json");
  PoseNetwork net(c, 4, 3);
  net->setMeanSizes(torch::full({6, 3}, 0.2));
  return net;
}

// A cloud of n points around z = depth (more points than the tiny network reads, so draws differ).
PoseQuery query(Category category, int n, float depth) {
  PoseQuery q;
  q.category = category;
  for (int i = 0; i < n; ++i)
    q.points.emplace_back(0.05f * std::sin(0.3f * i), 0.04f * std::cos(0.7f * i), depth + 0.03f * std::sin(1.1f * i));
  q.templateCode.assign(4, 0.1f);
  q.deformCode.assign(3, -0.2f);
  return q;
}

double difference(const ObjectPose& a, const ObjectPose& b) { return (a.R - b.R).norm() + (a.t - b.t).norm(); }

ObjectPose poseAbout(const Eigen::Vector3d& axis, double degrees, const Eigen::Vector3d& t) {
  ObjectPose p;
  p.R = Eigen::AngleAxisd(degrees * M_PI / 180.0, axis.normalized()).toRotationMatrix();
  p.t = t;
  p.size = Eigen::Vector3d(0.1, 0.2, 0.1);
  return p;
}

double angleDegrees(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return std::acos(std::clamp(((a * b.transpose()).trace() - 1) / 2, -1.0, 1.0)) * 180.0 / M_PI;
}
}  // namespace

TEST(PoseInference, AnObjectsPoseDependsOnItsOwnPointsOnly) {
  torch::set_num_threads(1);
  PoseNetwork net = makeNetwork();
  const PoseQuery a = query(Category::Mug, 700, 0.6f), b = query(Category::Can, 900, 0.8f);
  for (int subsets : {1, 3}) {
    const std::vector<ObjectPose> alone = estimatePoses(net, {a}, 1, subsets);
    const std::vector<ObjectPose> ab = estimatePoses(net, {a, b}, 1, subsets);
    const std::vector<ObjectPose> ba = estimatePoses(net, {b, a}, 1, subsets);
    EXPECT_LT(difference(alone[0], ab[0]), 1e-5) << subsets;
    EXPECT_LT(difference(ab[0], ba[1]), 1e-5) << subsets;
    EXPECT_LT(difference(ab[1], ba[0]), 1e-5) << subsets;
  }
  // Another seed draws other points.
  EXPECT_GT(difference(estimatePoses(net, {a}, 1)[0], estimatePoses(net, {a}, 2)[0]), 1e-6);
  EXPECT_NE(cloudSeed(1, a.points), cloudSeed(2, a.points));
  EXPECT_NE(cloudSeed(1, a.points), cloudSeed(1, b.points));
}

TEST(PoseInference, SeveralSubsetsGiveOneProperPoseAndBadCountsThrow) {
  torch::set_num_threads(1);
  PoseNetwork net = makeNetwork();
  const PoseQuery a = query(Category::Camera, 700, 0.6f);
  const std::vector<ObjectPose> four = estimatePoses(net, {a, a}, 1, 4);
  ASSERT_EQ(four.size(), 2u);
  EXPECT_NEAR(four[0].R.determinant(), 1.0, 1e-6);
  EXPECT_TRUE((four[0].R * four[0].R.transpose()).isIdentity(1e-6));
  EXPECT_GT(four[0].size.minCoeff(), 0);
  EXPECT_THROW(estimatePoses(net, {a}, 1, 0), std::invalid_argument);
}

TEST(PoseInference, CombiningEstimatesIgnoresAWrongMode) {
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY(), x = Eigen::Vector3d::UnitX();
  // Three estimates near a 30 degree heading, one turned half round (a heading flip).
  std::vector<ObjectPose> e = {poseAbout(y, 28, {0.0, 0.0, 1.0}), poseAbout(y, 30, {0.01, 0.0, 1.0}),
                               poseAbout(y, 34, {0.02, 0.0, 1.0}), poseAbout(y, 210, {0.5, 0.0, 1.0})};
  const ObjectPose c = combinePoseEstimates(e, Category::Camera);
  EXPECT_LT(angleDegrees(c.R, poseAbout(y, 30.67, {}).R), 0.2);  // the inliers' mean heading
  EXPECT_NEAR(c.t.x(), 0.01, 1e-9);                              // the flip's translation left out
  EXPECT_NEAR(c.R.determinant(), 1.0, 1e-9);

  // A bottle is symmetric about y: headings do not matter, a tilted y axis does.
  std::vector<ObjectPose> b = {poseAbout(y, 10, {0, 0, 1}), poseAbout(y, 200, {0, 0, 1.02}),
                               poseAbout(x, 60, {0, 0, 1.5})};
  const ObjectPose cb = combinePoseEstimates(b, Category::Bottle);
  EXPECT_NEAR(cb.t.z(), 1.01, 1e-9);
  EXPECT_GT(cb.R.col(1).dot(y), 0.999);

  EXPECT_TRUE(combinePoseEstimates({e[3]}, Category::Camera).R.isApprox(e[3].R));
  EXPECT_THROW(combinePoseEstimates({}, Category::Camera), std::invalid_argument);
}
