// The heading search: points seen on one side of a shipped camera, laptop and mug, at a
// known pose, are given to the search under that pose turned about its up axis; it must turn it
// back (and move it back: a turn about the box centre moves an off-centre body), and leave the
// true pose as it is.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/field/field_mesh.h"
#include "core/field/heading_search.h"

using namespace dtf;
using namespace dtf::field;

namespace {
constexpr double kPi = 3.14159265358979323846;

std::shared_ptr<const FieldWeights> shippedWeights() {
  return std::make_shared<const FieldWeights>(
      readFieldWeights(std::filesystem::path(DTF_SOURCE_DIR) / "assets/field/field.dtfw"));
}

ObjectPose truePose() {
  ObjectPose p;
  // Seen from above and in front, as the data's cameras see a table: tilted 30 degrees.
  const Eigen::AngleAxisd tilt(-kPi / 6, Eigen::Vector3d::UnitX());
  p.R = tilt.toRotationMatrix() * rotationAboutY(0.4);
  p.t = Eigen::Vector3d(0.05, -0.02, 0.8);
  p.size = Eigen::Vector3d(0.12, 0.08, 0.07);
  return p;
}

// The shape's surface at the pose, only the vertices facing the camera at the origin (a depth
// image sees one side), in the camera frame.
std::vector<Eigen::Vector3f> visibleSurface(const FieldEvaluator& shape, const ObjectPose& pose) {
  ShapeMeshOptions mo;
  mo.resolution = 48;
  const TriangleMesh mesh = extractShapeMesh(shape, mo);
  std::vector<Eigen::Vector3f> normals(mesh.vertices.size(), Eigen::Vector3f::Zero());
  for (const Eigen::Vector3i& f : mesh.triangles) {
    const Eigen::Vector3f n = (mesh.vertices[f[1]] - mesh.vertices[f[0]]).cross(mesh.vertices[f[2]] - mesh.vertices[f[0]]);
    for (int k = 0; k < 3; ++k) normals[f[k]] += n;
  }
  std::vector<Eigen::Vector3f> out;
  const double s = pose.scale();
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d x = pose.R * (s * mesh.vertices[i].cast<double>()) + pose.t;
    const Eigen::Vector3d n = pose.R * normals[i].cast<double>();
    if (n.dot(x) < 0) out.push_back(x.cast<float>());
  }
  return out;
}

double headingErrorDegrees(const ObjectPose& a, const ObjectPose& b) {
  const Eigen::Matrix3d d = a.R.transpose() * b.R;
  return std::acos(std::clamp((d.trace() - 1) / 2, -1.0, 1.0)) * 180 / kPi;
}
}  // namespace

class HeadingSearchShipped : public ::testing::TestWithParam<Category> {};

TEST_P(HeadingSearchShipped, TurnsAWrongHeadingBackAndKeepsTheRightOne) {
  const auto w = shippedWeights();
  const Category c = GetParam();
  const FieldEvaluator shape(*w, instanceShape(*w, w->instancesOf(c).at(1)));
  const ObjectPose truth = truePose();
  const std::vector<Eigen::Vector3f> points = visibleSurface(shape, truth);
  ASSERT_GT(points.size(), 200u);

  HeadingSearchOptions o;
  o.points = 256;
  const HeadingSearchResult kept = searchHeading(shape, points, truth, o);
  EXPECT_LT(headingErrorDegrees(kept.pose, truth), 4.0) << categoryName(c);
  EXPECT_LT((kept.pose.t - truth.t).norm(), 0.005);

  for (double turn : {-100.0, 70.0, 160.0}) {
    ObjectPose wrong = truth;
    wrong.R = truth.R * rotationAboutY(turn * kPi / 180);
    const HeadingSearchResult r = searchHeading(shape, points, wrong, o);
    EXPECT_TRUE(r.changed) << categoryName(c) << " turned " << turn;
    // The mug's heading rests on its handle, a small part of its surface: it comes back less exactly.
    const double tolerance = c == Category::Mug ? 10.0 : 5.0;
    EXPECT_LT(headingErrorDegrees(r.pose, truth), tolerance) << categoryName(c) << " turned " << turn;
    EXPECT_LT((r.pose.t - truth.t).norm(), 0.01) << categoryName(c) << " turned " << turn;
    EXPECT_LT(r.residual, r.startResidual);
    EXPECT_GT(r.evaluations, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Asymmetric, HeadingSearchShipped, ::testing::Values(Category::Camera, Category::Laptop, Category::Mug),
                         [](const auto& info) { return std::string(categoryName(info.param)); });

TEST(HeadingSearch, TooFewPointsLeaveThePose) {
  const auto w = shippedWeights();
  const FieldEvaluator shape(*w, categoryTemplate(*w, Category::Mug));
  const ObjectPose p = truePose();
  const HeadingSearchResult r = searchHeading(shape, {Eigen::Vector3f(0, 0, 0.8f)}, p);
  EXPECT_FALSE(r.changed);
  EXPECT_TRUE(r.pose.R.isApprox(p.R));
  EXPECT_TRUE(r.pose.t.isApprox(p.t));
}

// The local search (coarseSpanDeg < 360) corrects a small heading error and never turns further
// than its span and fine turns reach, however wrong the start.
TEST(HeadingSearch, ALocalSearchCorrectsASmallErrorAndStaysNearItsStart) {
  const auto w = shippedWeights();
  const FieldEvaluator shape(*w, instanceShape(*w, w->instancesOf(Category::Mug).at(1)));
  const ObjectPose truth = truePose();
  const std::vector<Eigen::Vector3f> points = visibleSurface(shape, truth);
  HeadingSearchOptions o;
  o.coarseHeadings = 5;
  o.coarseSpanDeg = 40;  // 0, +-8, +-16 degrees
  o.fineRounds = 2;      // then 4 and 2
  o.switchRatio = 0.95f;
  const double reach = 16 + 4 + 2 + 0.5;
  for (double turn : {-12.0, 9.0}) {
    ObjectPose wrong = truth;
    wrong.R = truth.R * rotationAboutY(turn * kPi / 180);
    const HeadingSearchResult r = searchHeading(shape, points, wrong, o);
    EXPECT_TRUE(r.changed) << turn;
    EXPECT_LT(headingErrorDegrees(r.pose, truth), 4.0) << turn;
    EXPECT_LE(headingErrorDegrees(r.pose, wrong), reach) << turn;
  }
  ObjectPose far = truth;
  far.R = truth.R * rotationAboutY(120 * kPi / 180);
  const HeadingSearchResult r = searchHeading(shape, points, far, o);
  EXPECT_LE(headingErrorDegrees(r.pose, far), reach);
  EXPECT_GT(headingErrorDegrees(r.pose, truth), 90.0);
}
