// The pieces of the thin-structure measurement (`dtf field thin-parts`): connected pieces of a
// mesh, exact point-to-mesh distance, local thickness through an SDF, and the coverage of a
// truth's thin parts by a reconstruction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/marching_cubes_dense.h"
#include "core/geometry/mesh_components.h"
#include "core/geometry/mesh_distance.h"
#include "core/geometry/sdf_thickness.h"
#include "core/geometry/thin_structure_coverage.h"

namespace dtf {
namespace {

BatchedField batched(const PointSdf& f) {
  return [f](const std::vector<Eigen::Vector3f>& pts, std::vector<float>& sdf) {
    sdf.resize(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) sdf[i] = f(pts[i]);
  };
}

TriangleMesh mesh(const PointSdf& f, int resolution = 64) {
  MarchingCubesGrid grid;
  grid.resolution = resolution;
  return marchingCubesDense(batched(f), grid);
}

float box(const Eigen::Vector3f& p, const Eigen::Vector3f& centre, const Eigen::Vector3f& half) {
  const Eigen::Vector3f q = (p - centre).cwiseAbs() - half;
  return q.cwiseMax(0.f).norm() + std::min(q.maxCoeff(), 0.f);
}

// A ring (torus, major 0.3, minor 0.06) with `cuts` slots of width 0.04 cut through it.
PointSdf cutRing(int cuts) {
  return [cuts](const Eigen::Vector3f& p) {
    const Eigen::Vector2f q(std::hypot(p.x(), p.z()) - 0.3f, p.y());
    float d = q.norm() - 0.06f;
    if (cuts >= 1) d = std::max(d, -box(p, {0.3f, 0, 0}, {0.1f, 0.1f, 0.02f}));
    if (cuts >= 2) d = std::max(d, -box(p, {-0.3f, 0, 0}, {0.1f, 0.1f, 0.02f}));
    return d;
  };
}

TEST(MeshComponents, ACutRingFallsIntoAsManyPiecesAsItHasCutsBeyondTheFirst) {
  EXPECT_EQ(meshComponents(mesh(cutRing(0))).count(), 1);
  EXPECT_EQ(meshComponents(mesh(cutRing(1))).count(), 1);
  const MeshComponents two = meshComponents(mesh(cutRing(2)));
  ASSERT_EQ(two.count(), 2);
  // The two halves are mirror images: equal areas, summing to the whole.
  EXPECT_NEAR(two.area[0], two.area[1], 1e-3 * two.totalArea);
  EXPECT_NEAR(two.area[0] + two.area[1], two.totalArea, 1e-9 * two.totalArea);
}

TEST(MeshComponents, SpecksBelowTheFractionAreNotCountedAndSeamDuplicatesAreWelded) {
  // A big sphere and a small one far from it.
  const MeshComponents c = meshComponents(mesh([](const Eigen::Vector3f& p) {
    return std::min(p.norm() - 0.3f, (p - Eigen::Vector3f(0.45f, 0.45f, 0.45f)).norm() - 0.03f);
  }));
  EXPECT_EQ(c.count(), 2);
  EXPECT_EQ(c.countAtLeast(0.05), 1);
  EXPECT_EQ(c.countAtLeast(0.0), 2);
  // Two triangles sharing an edge by position only (separate vertex indices) are one piece.
  TriangleMesh quad;
  quad.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  quad.triangles = {{0, 1, 2}, {3, 4, 5}};
  EXPECT_EQ(meshComponents(quad).count(), 1);
  quad.vertices[3] = {1.001f, 0, 0};
  quad.vertices[5] = {0, 1.001f, 0};
  EXPECT_EQ(meshComponents(quad).count(), 2);
  EXPECT_EQ(meshComponents(TriangleMesh{}).count(), 0);
}

TEST(MeshDistance, ClosestPointOnATriangleInEachRegion) {
  const Eigen::Vector3f a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(closestPointOnTriangle({0.2f, 0.2f, 0.5f}, a, b, c).isApprox(Eigen::Vector3f(0.2f, 0.2f, 0)));
  EXPECT_TRUE(closestPointOnTriangle({-1, -1, 0}, a, b, c).isApprox(a));
  EXPECT_TRUE(closestPointOnTriangle({2, -0.5f, 0}, a, b, c).isApprox(b));
  EXPECT_TRUE(closestPointOnTriangle({-0.5f, 3, 0}, a, b, c).isApprox(c));
  EXPECT_TRUE(closestPointOnTriangle({0.5f, -1, 1}, a, b, c).isApprox(Eigen::Vector3f(0.5f, 0, 0)));
  EXPECT_TRUE(closestPointOnTriangle({-2, 0.25f, 0}, a, b, c).isApprox(Eigen::Vector3f(0, 0.25f, 0)));
  EXPECT_TRUE(closestPointOnTriangle({1, 1, 0}, a, b, c).isApprox(Eigen::Vector3f(0.5f, 0.5f, 0)));
}

TEST(MeshDistance, DistancesToASphereMeshWithinTheRadiusOnly) {
  const TriangleMesh sphere = mesh([](const Eigen::Vector3f& p) { return p.norm() - 0.3f; }, 64);
  const MeshDistanceIndex index(sphere, 0.01f);
  const float cell = 1.1f / 64;
  for (float r : {0.25f, 0.29f, 0.3f, 0.31f, 0.33f}) {
    const Eigen::Vector3f p = r * Eigen::Vector3f(0.36f, 0.48f, 0.8f);
    const float d = index.distanceWithin(p, 0.06f);
    // The mesh lies within a small fraction of a cell of the sphere.
    EXPECT_NEAR(d, std::abs(r - 0.3f), 0.05f * cell) << r;
  }
  EXPECT_EQ(index.distanceWithin({0, 0, 0}, 0.1f), std::numeric_limits<float>::infinity());
  EXPECT_EQ(index.distanceWithin({0.5f, 0, 0}, 0.1f), std::numeric_limits<float>::infinity());
  EXPECT_NEAR(index.distanceWithin({0.5f, 0, 0}, 0.3f), 0.2f, 0.05f * cell);
  EXPECT_THROW(MeshDistanceIndex(sphere, 0.f), std::invalid_argument);
}

TEST(SdfThickness, ASlabIsAsThickAsItIsAndASphereIsItsDiameter) {
  const PointSdf slab = [](const Eigen::Vector3f& p) { return std::abs(p.y()) - 0.02f; };
  EXPECT_NEAR(thicknessAlongInwardNormal(slab, {0.1f, 0.02f, 0}, {0, 1, 0}), 0.04f, 2e-4f);
  // A start point a little outside or inside the surface.
  EXPECT_NEAR(thicknessAlongInwardNormal(slab, {0.1f, 0.023f, 0}, {0, 1, 0}), 0.04f, 2e-4f);
  EXPECT_NEAR(thicknessAlongInwardNormal(slab, {0.1f, 0.018f, 0}, {0, 1, 0}), 0.04f, 2e-4f);
  const PointSdf sphere = [](const Eigen::Vector3f& p) { return p.norm() - 0.3f; };
  EXPECT_NEAR(thicknessAlongInwardNormal(sphere, {0, 0, 0.3f}, {0, 0, 1}), 0.6f, 2e-4f);
  SdfThicknessOptions o;
  o.maxThickness = 0.5f;
  EXPECT_EQ(thicknessAlongInwardNormal(sphere, {0, 0, 0.3f}, {0, 0, 1}, o), std::numeric_limits<float>::infinity());
  // Too far outside to be a surface point.
  EXPECT_EQ(thicknessAlongInwardNormal(sphere, {0, 0, 0.4f}, {0, 0, 1}), std::numeric_limits<float>::infinity());
}

// A 20 cm block (at metric scale 1) with an 8 mm plate sticking out of it 29 cm.
float blockAndPlate(const Eigen::Vector3f& p) {
  return std::min(box(p, {-0.2f, 0, 0}, {0.1f, 0.1f, 0.1f}), box(p, {0.04f, 0, 0}, {0.15f, 0.004f, 0.1f}));
}

TEST(ThinStructureCoverage, APerfectReconstructionCoversEverythingAndOneWithoutThePlateMissesTheThinPart) {
  const TriangleMesh truthMesh = mesh(blockAndPlate, 256);
  ThinStructureTruth truth;
  truth.mesh = &truthMesh;
  truth.sdf = blockAndPlate;
  truth.part = [](const Eigen::Vector3f& p) { return p.x() < -0.1f + 1e-3f ? 0 : 1; };
  truth.partNames = {"block", "plate"};
  truth.metricScale = 1;  // canonical units are metres
  ThinStructureOptions o;
  o.surfaceSamples = 4000;
  o.thinMm = 10;
  o.withinMm = 1;

  const ThinStructureResult same = measureThinStructure(truth, truthMesh, o);
  EXPECT_EQ(same.truthPieces, 1);
  EXPECT_EQ(same.reconPieces, 1);
  EXPECT_EQ(same.covered, same.samples);
  EXPECT_EQ(same.thinCovered, same.thinSamples);
  // The plate's two faces are thin (0.116 m^2), its rim and the block (0.24 m^2) are not.
  EXPECT_GT(same.thinSamples, 0.28 * same.samples);
  EXPECT_LT(same.thinSamples, 0.36 * same.samples);
  ASSERT_EQ(same.parts.size(), 2u);
  EXPECT_EQ(same.parts[0].thinSamples, 0);
  EXPECT_EQ(same.parts[1].thinSamples, same.thinSamples);
  EXPECT_EQ(same.thinFieldOpen, -1);

  // The block alone: the plate is missed, and a field that is positive across it is "open" there.
  const PointSdf blockOnly = [](const Eigen::Vector3f& p) { return box(p, {-0.2f, 0, 0}, {0.1f, 0.1f, 0.1f}); };
  const TriangleMesh block = mesh(blockOnly, 128);
  const BatchedField blockField = batched(blockOnly);
  const ThinStructureResult missing = measureThinStructure(truth, block, o, &blockField);
  EXPECT_EQ(missing.thinCovered, 0);
  EXPECT_GT(missing.coverage(), 0.6);
  EXPECT_LT(missing.coverage(), 0.7);
  EXPECT_EQ(missing.thinFieldOpen, missing.thinSamples);
  // The plate cut in two, and a field that keeps the plate: pieces differ, nothing is open.
  const PointSdf cut = [](const Eigen::Vector3f& p) { return std::max(blockAndPlate(p), -box(p, {0.05f, 0, 0}, {0.01f, 0.1f, 0.2f})); };
  const BatchedField truthField = batched(blockAndPlate);
  const ThinStructureResult split = measureThinStructure(truth, mesh(cut, 256), o, &truthField);
  EXPECT_EQ(split.reconPieces, 2);
  EXPECT_EQ(split.thinFieldOpen, 0);
  EXPECT_LT(split.thinCoverage(), 0.97);
  EXPECT_GT(split.thinCoverage(), 0.85);
}

}  // namespace
}  // namespace dtf
