// The revolved-profile distance (bucketed by height for speed) equals the brute-force distance to
// every segment with the crossing-number sign, and fillets are tangent arcs of the asked radius.
#include <gtest/gtest.h>

#include "core/data/profile_curves.h"
#include "core/data/random.h"
#include "core/data/revolved_profile.h"
#include "core/data/sdf_primitives.h"

namespace dtf {
namespace {

float bruteForce(const std::vector<Eigen::Vector2f>& pts, const Eigen::Vector2f& q) {
  float d = sdf::polylineDistance2d(pts, q);
  bool inside = false;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const auto &a = pts[i], &b = pts[i + 1];
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
  }
  return inside ? -d : d;
}

TEST(DataShapesProfile, BucketedDistanceEqualsBruteForce) {
  // A cup-like cross-section: out along the bottom, up a wavy wall, over a rim, down inside.
  std::vector<Eigen::Vector2f> pts = filletPolyline({{0, 0}, {1, 0}, {1.2f, 2}, {1.1f, 2}, {0.9f, 0.2f}, {0, 0.2f}},
                                                    {0, 0.2f, 0.05f, 0.05f, 0.1f, 0});
  pts = subdividePolyline(pts, 0.1f);
  RevolvedProfile profile(pts);
  Rng rng(5);
  for (int i = 0; i < 20000; ++i) {
    Eigen::Vector2f q(static_cast<float>(rng.uniform(0, 2)), static_cast<float>(rng.uniform(-1, 3)));
    ASSERT_NEAR(profile.distance2d(q), bruteForce(pts, q), 1e-5f) << q.transpose();
  }
  EXPECT_LT(profile.distance2d({1.05f, 1.0f}), 0.0f);  // in the wall
  EXPECT_GT(profile.distance2d({0.5f, 1.0f}), 0.0f);   // in the cup's hollow
  Eigen::AlignedBox3f box = profile.bounds();
  float rMax = 0;
  for (const auto& p : pts) rMax = std::max(rMax, p.x());
  EXPECT_FLOAT_EQ(box.max().x(), rMax);
  EXPECT_FLOAT_EQ(box.min().y(), 0.0f);
  EXPECT_FLOAT_EQ(box.max().y(), 2.0f);
}

TEST(DataShapesProfile, FilletIsATangentArc) {
  std::vector<Eigen::Vector2f> pts = filletPolyline({{0, 0}, {1, 0}, {1, 1}}, {0, 0.3f, 0}, 0.05f);
  // Every arc point is 0.3 from the centre (0.7, 0.3).
  int onArc = 0;
  for (const auto& p : pts)
    if (p.x() > 0.69f && p.y() < 0.31f && p.y() > 0) {
      EXPECT_NEAR((p - Eigen::Vector2f(0.7f, 0.3f)).norm(), 0.3f, 1e-5f);
      ++onArc;
    }
  EXPECT_GT(onArc, 5);
  EXPECT_EQ(pts.front(), Eigen::Vector2f(0, 0));
  EXPECT_EQ(pts.back(), Eigen::Vector2f(1, 1));
}

TEST(DataShapesProfile, PrimitivesAreExactDistances) {
  // Rounded box: a point straight above a face and one off a rounded corner.
  Eigen::Vector3f half(1, 2, 3);
  EXPECT_NEAR(sdf::roundBox({0, 2.5f, 0}, half, 0.2f), 0.5f, 1e-6f);
  EXPECT_NEAR(sdf::roundBox({0, 0, 0}, half, 0.2f), -1.0f, 1e-6f);
  EXPECT_NEAR(sdf::roundBox({2, 3, 0}, half, 0.2f), std::sqrt(1.2f * 1.2f + 1.2f * 1.2f) - 0.2f, 1e-5f);
  EXPECT_NEAR(sdf::cylinderZ({3, 0, 0.5f}, 1, 0, 1), 2.0f, 1e-6f);
  EXPECT_NEAR(sdf::cylinderZ({0, 0, 0.5f}, 1, 0, 1), -0.5f, 1e-6f);
  EXPECT_NEAR(sdf::roundedSlab({0, 0.6f, 0}, 1, 0.5f, 1, 0.3f, 0.1f), 0.1f, 1e-6f);
  EXPECT_NEAR(sdf::roundedSlab({1.5f, 0, 1.5f}, 1, 0.5f, 1, 0.3f, 0.1f), std::sqrt(2.0f) * 0.8f - 0.3f, 1e-5f);
  std::vector<Eigen::Vector2f> curve = {{0, 0}, {1, 0}};
  EXPECT_NEAR(sdf::ribbonTube(curve, {0.5f, 0.3f, 0.0f}, 0.2f, 0.1f), 0.2f, 1e-6f);
  EXPECT_NEAR(sdf::ribbonTube(curve, {0.5f, 0.0f, 0.5f}, 0.2f, 0.1f), 0.2f, 1e-6f);
}

}  // namespace
}  // namespace dtf
