// The IR alignment step on the shipped field: points on a mug's surface, a start pose 1.5 cm off
// and 15% too large. With the scale free the alignment shrinks the object towards its true size;
// with it fixed (SdfAlignmentOptions::optimiseScale = false, the default) the
// size stays exactly the start's while the translation still moves onto the points.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <Eigen/Geometry>
#include <cmath>

#include "nets/pipeline/refine_sdf_alignment.h"
#include "shipped_field_surface.h"

using namespace dtf;
using namespace dtf::nets;

namespace {
// Points on mug_0000's surface at a pose seen from above.
struct Scene {
  FieldModel field = test::shippedField();
  ObjectPose truth;
  PoseQuery observed;
};

Scene mugScene() {
  Scene s;
  s.truth.R = Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitX()).toRotationMatrix();
  s.truth.t = Eigen::Vector3d(0.0, 0.02, 0.7);
  s.truth.size = Eigen::Vector3d(0.11, 0.09, 0.08);
  s.observed = test::surfaceQuery(s.field, "mug_0000", s.truth);
  return s;
}

SdfAlignmentResult align(Scene& s, const ObjectPose& start, const SdfAlignmentOptions& o) {
  return alignToField(s.field, s.observed.category, s.observed.deformCode, s.observed.points, start, o);
}

ObjectPose offStart(const ObjectPose& truth) {
  ObjectPose p = truth;
  p.t += Eigen::Vector3d(0.015, 0.0, 0.0);
  p.size *= 1.15;
  return p;
}
}  // namespace

TEST(SdfAlignment, FreeScaleShrinksATooLargeStartTowardsTheTruth) {
  torch::manual_seed(0);
  Scene s = mugScene();
  const ObjectPose start = offStart(s.truth);
  SdfAlignmentOptions o;
  o.optimiseScale = true;
  o.optimiseCode = false;
  o.steps = 60;
  const SdfAlignmentResult r = align(s, start, o);
  const double startRatio = start.scale() / s.truth.scale(), endRatio = r.pose.scale() / s.truth.scale();
  EXPECT_LT(std::abs(endRatio - 1), 0.5 * std::abs(startRatio - 1))
      << "scale ratio " << startRatio << " -> " << endRatio;
  EXPECT_LT(r.finalLoss, r.initialLoss);
}

TEST(SdfAlignment, FixedScaleKeepsTheStartSizeAndStillMovesTheTranslation) {
  torch::manual_seed(0);
  Scene s = mugScene();
  const ObjectPose start = offStart(s.truth);
  SdfAlignmentOptions o;
  EXPECT_FALSE(o.optimiseScale) << "the default keeps the regression's size";
  o.optimiseCode = false;
  o.steps = 60;
  const SdfAlignmentResult r = align(s, start, o);
  EXPECT_NEAR((r.pose.size - start.size).norm(), 0.0, 1e-6);  // float round-off of s0 exp(0)
  EXPECT_LT((r.pose.t - s.truth.t).norm(), (start.t - s.truth.t).norm());
  EXPECT_LT(r.finalLoss, r.initialLoss);
}
