// The pipeline's heading check on the shipped field: a camera seen at a wrongly turned pose is
// turned back, a mug (not in the all-round search) and a bottle (symmetric) are left alone; the
// local check turns a slightly wrong mug back and nothing else.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>

#include "core/common/error.h"
#include "nets/field/model_io.h"
#include "nets/field/query.h"
#include "nets/field/weights_export.h"
#include "nets/pipeline/heading_check.h"
#include "shipped_field_surface.h"

using namespace dtf;
using namespace dtf::nets;
using dtf::nets::test::shippedField;
using dtf::nets::test::surfaceQuery;

namespace {
// Seen from above and in front, turned a little about its up axis.
ObjectPose tiltedPose() {
  ObjectPose p;
  p.R = Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitX()).toRotationMatrix() *
        Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  p.t = Eigen::Vector3d(0.02, 0.03, 0.75);
  p.size = Eigen::Vector3d(0.12, 0.08, 0.07);
  return p;
}

double angleDegrees(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return std::acos(std::clamp(((a.transpose() * b).trace() - 1) / 2, -1.0, 1.0)) * 180 / 3.14159265358979323846;
}
}  // namespace

TEST(HeadingCheckShippedField, TurnsACameraBackAndLeavesOtherCategories) {
  torch::set_num_threads(1);
  FieldModel field = shippedField();
  const ObjectPose truth = tiltedPose();
  const std::vector<PoseQuery> queries{surfaceQuery(field, "camera_0002", truth), surfaceQuery(field, "mug_0002", truth),
                                       surfaceQuery(field, "bottle_0002", truth)};
  ObjectPose turned = truth;
  turned.R = truth.R * rotationAboutY(2.0);  // about 115 degrees off
  std::vector<ObjectPose> poses(3, turned);

  HeadingCheckOptions o;
  o.enabled = true;
  o.weights = plainFieldWeights(field);
  EXPECT_EQ(checkHeadings(field, queries, poses, o), 1);
  EXPECT_LT(angleDegrees(poses[0].R, truth.R), 5.0);
  EXPECT_LT((poses[0].t - truth.t).norm(), 0.01);
  EXPECT_TRUE(poses[1].R.isApprox(turned.R)) << "mugs are not searched";
  EXPECT_TRUE(poses[2].R.isApprox(turned.R)) << "a bottle has no heading";

  o.enabled = false;
  std::vector<ObjectPose> untouched(3, turned);
  EXPECT_EQ(checkHeadings(field, queries, untouched, o), 0);
  EXPECT_TRUE(untouched[0].R.isApprox(turned.R));
}

TEST(HeadingCheckShippedField, TheLocalCheckTurnsASlightlyWrongMugBackAndNothingElse) {
  torch::set_num_threads(1);
  FieldModel field = shippedField();
  const ObjectPose truth = tiltedPose();
  const std::vector<PoseQuery> queries{surfaceQuery(field, "mug_0002", truth), surfaceQuery(field, "camera_0002", truth)};
  ObjectPose turned = truth;
  turned.R = truth.R * rotationAboutY(12 * 3.14159265358979323846 / 180);
  std::vector<ObjectPose> poses(2, turned);

  HeadingCheckOptions o;
  o.localEnabled = true;  // the all-round check stays off
  o.weights = plainFieldWeights(field);
  EXPECT_LT(o.localSearch.coarseSpanDeg, 360);
  EXPECT_EQ(checkHeadings(field, queries, poses, o), 1);
  EXPECT_LT(angleDegrees(poses[0].R, truth.R), 4.0);
  EXPECT_TRUE(poses[1].R.isApprox(turned.R)) << "cameras are left to the all-round check";
}
