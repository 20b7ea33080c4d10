// Marching cubes against analytic signed-distance fields: accuracy, topology (watertight,
// consistently outward), dense == sparse, and how many evaluations the sparse variant saves.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <random>

#include "core/geometry/marching_cubes_cases.h"
#include "core/geometry/marching_cubes_dense.h"
#include "core/geometry/marching_cubes_sparse.h"

namespace dtf {
namespace {

BatchedField sphereField(float radius, Eigen::Vector3f centre = Eigen::Vector3f::Zero()) {
  return [=](const std::vector<Eigen::Vector3f>& pts, std::vector<float>& sdf) {
    sdf.resize(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) sdf[i] = (pts[i] - centre).norm() - radius;
  };
}

BatchedField torusField(float major, float minor) {
  return [=](const std::vector<Eigen::Vector3f>& pts, std::vector<float>& sdf) {
    sdf.resize(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector2f q(std::hypot(pts[i].x(), pts[i].z()) - major, pts[i].y());
      sdf[i] = q.norm() - minor;
    }
  };
}

// Every undirected edge in exactly two triangles, in opposite directions (so orientation is
// consistent). Returns the number of undirected edges.
size_t expectClosedAndOriented(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  size_t problems = 0;
  for (const auto& [e, count] : directed) {
    if (count != 1 || directed.count({e.second, e.first}) != 1 || directed.at({e.second, e.first}) != 1) ++problems;
  }
  EXPECT_EQ(problems, 0u) << "edges not shared by exactly two consistently oriented triangles";
  return directed.size() / 2;
}

double signedVolume(const TriangleMesh& mesh) {
  double v = 0;
  for (const auto& t : mesh.triangles)
    v += mesh.vertices[t[0]].cast<double>().dot(mesh.vertices[t[1]].cast<double>().cross(mesh.vertices[t[2]].cast<double>())) / 6;
  return v;
}

TEST(MarchingCubesCases, AllPatternsBuildAndComplementsMatch) {
  EXPECT_TRUE(marchingCubesCase(0).empty());
  EXPECT_TRUE(marchingCubesCase(255).empty());
  for (int p = 1; p < 255; ++p) EXPECT_FALSE(marchingCubesCase(p).empty()) << p;
  // A single inside corner is cut off by one triangle.
  EXPECT_EQ(marchingCubesCase(1).size(), 1u);
  EXPECT_EQ(marchingCubesCase(0x80).size(), 1u);
}

TEST(MarchingCubes, SphereRadiusError) {
  const float r = 0.3f;
  MarchingCubesGrid grid{0.55f, 64};
  const TriangleMesh mesh = marchingCubesDense(sphereField(r), grid);
  ASSERT_FALSE(mesh.empty());
  double maxError = 0;
  for (const auto& v : mesh.vertices) maxError = std::max(maxError, std::abs(double(v.norm()) - r));
  // Linear interpolation of an exact SDF along a grid edge: error well below a tenth of a cell.
  EXPECT_LT(maxError, 0.1 * grid.cellSize());
  EXPECT_NEAR(signedVolume(mesh), 4.0 / 3.0 * M_PI * r * r * r, 0.01 * 4.0 / 3.0 * M_PI * r * r * r);
  ASSERT_EQ(mesh.normals.size(), mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) EXPECT_GT(mesh.normals[i].dot(mesh.vertices[i].normalized()), 0.99f);
}

TEST(MarchingCubes, SphereIsWatertightOutwardGenusZero) {
  const TriangleMesh mesh = marchingCubesDense(sphereField(0.3f, {0.013f, -0.021f, 0.007f}), {0.55f, 32});
  const size_t edges = expectClosedAndOriented(mesh);
  EXPECT_EQ(static_cast<long>(mesh.vertices.size()) - static_cast<long>(edges) + static_cast<long>(mesh.triangles.size()), 2);
  EXPECT_GT(signedVolume(mesh), 0);  // counter-clockwise from outside
}

TEST(MarchingCubes, TorusIsWatertightGenusOne) {
  const TriangleMesh mesh = marchingCubesSparse(torusField(0.3f, 0.1f), {0.55f, 64});
  const size_t edges = expectClosedAndOriented(mesh);
  EXPECT_EQ(static_cast<long>(mesh.vertices.size()) - static_cast<long>(edges) + static_cast<long>(mesh.triangles.size()), 0);
  const double volume = 2 * M_PI * M_PI * 0.3 * 0.1 * 0.1;
  EXPECT_NEAR(signedVolume(mesh), volume, 0.02 * volume);
}

TEST(MarchingCubes, RandomFieldIsStillWatertight) {
  // Noise exercises every case, the ambiguous faces included; a positive border closes the surface.
  const int n = 12;
  for (uint32_t seed : {7u, 8u, 9u, 10u}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> noise(-1, 1);
  std::vector<float> values((n + 1) * (n + 1) * (n + 1));
  for (auto& v : values) v = noise(rng);
  MarchingCubesGrid grid{1.0f, n};
  BatchedField field = [&](const std::vector<Eigen::Vector3f>& pts, std::vector<float>& sdf) {
    sdf.resize(pts.size());
    for (size_t m = 0; m < pts.size(); ++m) {
      Eigen::Vector3i ijk = ((pts[m].array() + 1.0f) * n / 2.0f).round().cast<int>();
      const bool border = (ijk.array() == 0).any() || (ijk.array() == n).any();
      sdf[m] = border ? 1.0f : values[grid.pointIndex(ijk.x(), ijk.y(), ijk.z())];
    }
  };
  const TriangleMesh mesh = marchingCubesDense(field, grid);
  ASSERT_GT(mesh.triangles.size(), 100u);
  expectClosedAndOriented(mesh);
  }
}

void expectSameMesh(const TriangleMesh& a, const TriangleMesh& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (size_t i = 0; i < a.vertices.size(); ++i) ASSERT_EQ(a.vertices[i], b.vertices[i]) << i;
  for (size_t i = 0; i < a.triangles.size(); ++i) ASSERT_EQ(a.triangles[i], b.triangles[i]) << i;
}

TEST(MarchingCubes, SparseGivesTheDenseSurfaceWithFarFewerEvaluations) {
  const MarchingCubesGrid grid{0.55f, 64};
  for (const auto& field : {sphereField(0.3f, {0.02f, 0.0f, -0.03f}), torusField(0.3f, 0.1f)}) {
    MarchingCubesStats dense, sparse;
    const TriangleMesh a = marchingCubesDense(field, grid, 0, &dense);
    const TriangleMesh b = marchingCubesSparse(field, grid, {}, &sparse);
    expectSameMesh(a, b);
    EXPECT_EQ(dense.fieldEvaluations, 65u * 65u * 65u);
    EXPECT_EQ(dense.surfaceCells, sparse.surfaceCells);
    EXPECT_LT(sparse.fieldEvaluations * 5, dense.fieldEvaluations);
  }
}

// Two spheres and a thin slab: separate pieces, and a wall thinner than the level-2 cells, so the
// walk must start from every piece and reach the slab from where the coarse grid touches it.
BatchedField piecesField() {
  return [](const std::vector<Eigen::Vector3f>& pts, std::vector<float>& sdf) {
    sdf.resize(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
      const Eigen::Vector3f& p = pts[i];
      const float a = (p - Eigen::Vector3f(-0.2f, 0.1f, 0.05f)).norm() - 0.15f;
      const float b = (p - Eigen::Vector3f(0.25f, -0.2f, 0.1f)).norm() - 0.08f;
      const Eigen::Vector3f q = (p - Eigen::Vector3f(0.1f, 0.25f, -0.2f)).cwiseAbs() - Eigen::Vector3f(0.3f, 0.012f, 0.2f);
      const float slab = q.cwiseMax(0.f).norm() + std::min(q.maxCoeff(), 0.f);
      sdf[i] = std::min({a, b, slab});
    }
  };
}

TEST(MarchingCubes, SurfaceWalkGivesTheExactSparseMeshWithFewerEvaluations) {
  for (int resolution : {32, 64, 128}) {
    const MarchingCubesGrid grid{0.55f, resolution};
    for (const auto& field : {sphereField(0.3f, {0.02f, 0.0f, -0.03f}), torusField(0.3f, 0.1f), piecesField()}) {
      MarchingCubesStats exact, walked;
      SparseMarchingCubesOptions options;
      options.lipschitzBound = 1.5f;  // what the field's meshing uses
      const TriangleMesh a = marchingCubesSparse(field, grid, options, &exact);
      ASSERT_GT(a.triangles.size(), 100u);
      for (int levels : {1, 2}) {
        options.walkLevels = levels;
        const TriangleMesh b = marchingCubesSparse(field, grid, options, &walked);
        expectSameMesh(a, b);
        EXPECT_EQ(exact.surfaceCells, walked.surfaceCells);
        EXPECT_LT(walked.fieldEvaluations * 4, exact.fieldEvaluations * 3) << resolution << " " << levels;
      }
    }
  }
}

TEST(MarchingCubes, OddResolutionAndBatchLimitsStillWork) {
  const MarchingCubesGrid grid{0.55f, 27};
  size_t largestBatch = 0;
  BatchedField inner = sphereField(0.25f);
  BatchedField field = [&](const std::vector<Eigen::Vector3f>& pts, std::vector<float>& sdf) {
    largestBatch = std::max(largestBatch, pts.size());
    inner(pts, sdf);
  };
  MarchingCubesStats stats;
  const TriangleMesh a = marchingCubesDense(field, grid, 0, &stats, 100);
  EXPECT_LE(largestBatch, 100u);
  largestBatch = 0;
  SparseMarchingCubesOptions options;
  options.maxBatch = 50;
  const TriangleMesh b = marchingCubesSparse(field, grid, options);
  EXPECT_LE(largestBatch, 50u);
  expectSameMesh(a, b);
}

TEST(MarchingCubes, NothingInsideGivesEmptyMesh) {
  EXPECT_TRUE(marchingCubesSparse(sphereField(0.01f, {2, 2, 2}), {0.55f, 32}).empty());
}

}  // namespace
}  // namespace dtf
