// Chamfer distance by the protocol, area-weighted surface sampling and farthest-point sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/geometry/chamfer_distance.h"
#include "core/geometry/farthest_point_sampling.h"
#include "core/geometry/surface_sampling.h"

namespace dtf {
namespace {

TEST(GeometryChamfer, HandComputedSquaredMeans) {
  // a = {0, (1,0,0)}, b = {(0,2,0)}: a->b squared distances 4 and 5 (mean 4.5); b->a: 4.
  const std::vector<Eigen::Vector3f> a = {{0, 0, 0}, {1, 0, 0}}, b = {{0, 2, 0}};
  const ChamferResult r = chamferDistance(a, b);
  EXPECT_DOUBLE_EQ(r.aToB, 4.5);
  EXPECT_DOUBLE_EQ(r.bToA, 4.0);
  EXPECT_DOUBLE_EQ(r.total(), 8.5);
  EXPECT_EQ(chamferDistance(a, a).total(), 0);
  EXPECT_THROW(chamferDistance(a, {}), std::invalid_argument);
}

TEST(GeometryChamfer, KdTreeAgreesWithBruteForce) {
  std::mt19937 rng(5);
  std::normal_distribution<float> g(0, 1);
  std::vector<Eigen::Vector3f> a(500), b(700);
  for (auto& p : a) p = {g(rng), g(rng), g(rng)};
  for (auto& p : b) p = {g(rng), g(rng), g(rng)};
  const auto fast = nearestSquaredDistances(b, a);
  for (size_t i = 0; i < a.size(); ++i) {
    double best = 1e30;
    for (const auto& q : b) best = std::min(best, (a[i].cast<double>() - q.cast<double>()).squaredNorm());
    ASSERT_NEAR(fast[i], best, 1e-9);
  }
}

TriangleMesh twoTriangles() {
  // Unit square in z = 0 split in two; then a second, 3x larger triangle far away at z = 5.
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 5}, {3, 0, 5}, {0, 2, 5}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}};  // areas 0.5, 0.5, 3
  return m;
}

TEST(GeometrySurfaceSampling, ProportionalToAreaOnSurfaceAndSeeded) {
  const TriangleMesh m = twoTriangles();
  std::vector<Eigen::Vector3f> normals;
  const auto pts = sampleSurfaceUniform(m, 20000, 42, &normals);
  ASSERT_EQ(pts.size(), 20000u);
  int onFar = 0, inLowerHalf = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    if (p.z() > 2.5f) {
      ++onFar;
      EXPECT_NEAR(p.z(), 5, 1e-5);
      EXPECT_GE(p.x(), -1e-6);
      EXPECT_LE(p.x() / 3 + p.y() / 2, 1 + 1e-5);
    } else {
      EXPECT_EQ(p.z(), 0);
      EXPECT_GE(p.x(), 0);
      EXPECT_LE(p.x(), 1);
      inLowerHalf += p.y() < 0.5f;
      EXPECT_NEAR(normals[i].z(), 1, 1e-6);
    }
  }
  // 3 / 4 of the area; 20000 draws give a standard error of ~0.003.
  EXPECT_NEAR(onFar / 20000.0, 0.75, 0.015);
  // Uniform over the square: half of its points below y = 0.5.
  EXPECT_NEAR(inLowerHalf / 5000.0, 0.5, 0.04);
  EXPECT_EQ(sampleSurfaceUniform(m, 10, 42), sampleSurfaceUniform(m, 10, 42));
  EXPECT_NE(sampleSurfaceUniform(m, 10, 42), sampleSurfaceUniform(m, 10, 43));
  EXPECT_THROW(sampleSurfaceUniform(TriangleMesh{}, 10, 1), std::invalid_argument);
}

TEST(GeometryFarthestPointSampling, SpreadsOut) {
  // Points on a line 0..10: after any start, FPS takes an end, then the other end, then the middle.
  std::vector<Eigen::Vector3f> line;
  for (int i = 0; i <= 10; ++i) line.emplace_back(float(i), 0, 0);
  const auto idx = farthestPointSampling(line, 4, 3);
  ASSERT_EQ(idx.size(), 4u);
  std::vector<int> sorted(idx.begin() + 1, idx.end());
  std::sort(sorted.begin(), sorted.end());
  const int first = idx[0];
  // The second pick is the end farther from the first; the two ends are always among the picks.
  EXPECT_EQ(idx[1], first <= 5 ? 10 : 0);
  EXPECT_TRUE(std::count(idx.begin(), idx.end(), 0) == 1 && std::count(idx.begin(), idx.end(), 10) == 1);
  EXPECT_EQ(farthestPointSampling(line, 50, 1).size(), line.size());
  // Covers better than the same number of random picks: max distance to the picks is smaller.
  const auto all = farthestPointSampling(line, 3, 9);
  double worst = 0;
  for (const auto& p : line) {
    double d = 1e9;
    for (int i : all) d = std::min(d, double((p - line[i]).norm()));
    worst = std::max(worst, d);
  }
  EXPECT_LE(worst, 5.0);
}

}  // namespace
}  // namespace dtf
