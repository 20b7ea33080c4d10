// Every category's generated mesh is a closed, consistently oriented, non-degenerate surface in
// the canonical frame, and the analytic SDF agrees with it (zero on it, the same inside/outside,
// the distance to it near the surface, Lipschitz 1).
#include <gtest/gtest.h>

#include <map>
#include <memory>

#include "core/data/random.h"
#include "core/data/shape_instance.h"
#include "data_shapes_test_util.h"

namespace dtf {
namespace {

constexpr uint64_t kSeeds[] = {11, 2024};
constexpr float kCell = 1.1f / 128;  // marching-cubes cell of the default resolution

const ShapeInstance& cachedShape(Category c, uint64_t seed) {
  static std::map<std::pair<int, uint64_t>, std::unique_ptr<ShapeInstance>> cache;
  auto& slot = cache[{categoryId(c), seed}];
  if (!slot) slot = std::make_unique<ShapeInstance>(generateShape(c, seed));
  return *slot;
}

std::string label(Category c, uint64_t seed) { return categoryName(c) + " seed " + std::to_string(seed); }

TEST(DataShapesMesh, WatertightAndNonDegenerate) {
  for (Category c : kCategories)
    for (uint64_t seed : kSeeds) {
      const ShapeInstance& s = cachedShape(c, seed);
      ASSERT_GT(s.mesh.triangles.size(), 1000u) << label(c, seed);
      EXPECT_EQ(test::watertightProblem(s.mesh), "") << label(c, seed);
      size_t degenerate = 0;
      for (const auto& t : s.mesh.triangles)
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || !(test::triangleArea(s.mesh, t) > 1e-14)) ++degenerate;
      EXPECT_EQ(degenerate, 0u) << label(c, seed);
      EXPECT_EQ(s.mesh.normals.size(), s.mesh.vertices.size());
      EXPECT_EQ(s.vertexParts.size(), s.mesh.vertices.size());
    }
}

TEST(DataShapesMesh, CanonicalFrameIsCentredWithDiagonalOne) {
  for (Category c : kCategories)
    for (uint64_t seed : kSeeds) {
      const ShapeInstance& s = cachedShape(c, seed);
      Eigen::AlignedBox3f box;
      for (const auto& v : s.mesh.vertices) box.extend(v);
      // The mesh lies within a fraction of a cell of the analytic surface the frame was fitted to.
      EXPECT_LT(box.center().norm(), 0.3f * kCell) << label(c, seed);
      EXPECT_NEAR(box.sizes().norm(), 1.0f, 0.5f * kCell) << label(c, seed);
      Eigen::Vector3f canonicalSize = (s.metricSize / s.metricScale).cast<float>();
      EXPECT_NEAR(canonicalSize.norm(), 1.0f, 1e-5f);
      EXPECT_LT((box.sizes() - canonicalSize).cwiseAbs().maxCoeff(), 0.5f * kCell) << label(c, seed);
    }
}

TEST(DataShapesMesh, SdfVanishesOnMeshVertices) {
  for (Category c : kCategories)
    for (uint64_t seed : kSeeds) {
      const ShapeInstance& s = cachedShape(c, seed);
      std::vector<float> d = evaluateSdf(s, s.mesh.vertices);
      double sum = 0, worst = 0;
      for (float v : d) {
        sum += std::abs(v);
        worst = std::max(worst, static_cast<double>(std::abs(v)));
      }
      // Linear interpolation along a grid edge is exact for a planar surface; curvature and the
      // kinks of hard unions (a laptop's lid meeting its base) leave a fraction of a cell.
      // Cameras also have sharp subtracted edges (lens recess, viewfinder bevel), where max(a, -b)
      // is below the true distance on one side: up to half a cell there.
      EXPECT_LT(worst, (c == Category::Camera ? 0.5 : 0.35) * kCell) << label(c, seed);
      EXPECT_LT(sum / d.size(), 0.02 * kCell) << label(c, seed);
    }
}

TEST(DataShapesMesh, SdfSignMatchesPointInMesh) {
  for (Category c : kCategories) {
    const ShapeInstance& s = cachedShape(c, kSeeds[0]);
    Rng rng(7);
    int checked = 0, inside = 0;
    for (int i = 0; i < 240; ++i) {
      Eigen::Vector3f p;
      if (i % 2 == 0) {
        for (int a = 0; a < 3; ++a) p[a] = static_cast<float>(rng.uniform(-0.55, 0.55));
      } else {  // near the surface, on either side
        size_t v = rng.below(s.mesh.vertices.size());
        p = s.mesh.vertices[v] + s.mesh.normals[v] * static_cast<float>(rng.uniform(-0.03, 0.03));
      }
      const float d = s.sdf(p);
      if (std::abs(d) < kCell) continue;  // the mesh may differ from the surface there
      ++checked;
      inside += d < 0;
      EXPECT_EQ(d < 0, test::insideMesh(s.mesh, p)) << label(c, kSeeds[0]) << " at " << p.transpose() << " sdf " << d;
    }
    EXPECT_GT(checked, 100) << label(c, kSeeds[0]);
    EXPECT_GT(inside, 10) << label(c, kSeeds[0]);
  }
}

TEST(DataShapesMesh, SdfIsTheDistanceNearTheSurface) {
  for (Category c : kCategories) {
    const ShapeInstance& s = cachedShape(c, kSeeds[1]);
    Rng rng(8);
    int close = 0, n = 0;
    for (int i = 0; i < 50; ++i) {
      size_t v = rng.below(s.mesh.vertices.size());
      Eigen::Vector3f p = s.mesh.vertices[v] + s.mesh.normals[v] * static_cast<float>(rng.uniform(0.01, 0.05));
      const float d = s.sdf(p);
      if (d <= 0) continue;  // the normal led back into the shape (a concave spot)
      const double meshDistance = test::distanceToMesh(s.mesh, p);
      // Lipschitz 1 means never more than the true distance; exact away from subtracted parts.
      EXPECT_LT(d, meshDistance + 0.25 * kCell) << label(c, kSeeds[1]) << " at " << p.transpose();
      close += std::abs(d - meshDistance) < 0.25 * kCell;
      ++n;
    }
    EXPECT_GT(n, 25);
    EXPECT_GE(close, 0.9 * n) << label(c, kSeeds[1]);
  }
}

TEST(DataShapesMesh, SdfIsLipschitzOne) {
  for (Category c : kCategories) {
    const ShapeInstance& s = cachedShape(c, kSeeds[0]);
    Rng rng(9);
    for (int i = 0; i < 2000; ++i) {
      Eigen::Vector3f a, b;
      for (int k = 0; k < 3; ++k) {
        a[k] = static_cast<float>(rng.uniform(-0.55, 0.55));
        b[k] = a[k] + static_cast<float>(rng.uniform(-0.05, 0.05));
      }
      ASSERT_LE(std::abs(s.sdf(a) - s.sdf(b)), (a - b).norm() * 1.001f + 1e-6f) << label(c, kSeeds[0]);
    }
  }
}

// Mean canonical position of the vertices of one named part.
Eigen::Vector3f partCentroid(const ShapeInstance& s, const std::string& part) {
  int k = static_cast<int>(std::find(s.partNames.begin(), s.partNames.end(), part) - s.partNames.begin());
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  int n = 0;
  for (size_t i = 0; i < s.mesh.vertices.size(); ++i)
    if (s.vertexParts[i] == k) {
      sum += s.mesh.vertices[i];
      ++n;
    }
  EXPECT_GT(n, 0) << categoryName(s.category) << " has no vertex of part " << part;
  return n ? Eigen::Vector3f(sum / n) : sum;
}

TEST(DataShapesMesh, OrientationConventions) {
  for (uint64_t seed : kSeeds) {
    const ShapeInstance& mug = cachedShape(Category::Mug, seed);
    EXPECT_GT(partCentroid(mug, "handle").x(), partCentroid(mug, "body").x() + 0.2f);  // handle towards +x
    EXPECT_NEAR(partCentroid(mug, "handle").z(), 0.0f, 0.01f);
    const ShapeInstance& laptop = cachedShape(Category::Laptop, seed);
    Eigen::Vector3f lid = partCentroid(laptop, "lid"), base = partCentroid(laptop, "base");
    EXPECT_GT(lid.y(), base.y() + 0.1f);  // screen above the keyboard
    EXPECT_LT(lid.z(), base.z() - 0.1f);  // hinge at the back (-z): the lid rises behind the base
    const ShapeInstance& camera = cachedShape(Category::Camera, seed);
    EXPECT_GT(partCentroid(camera, "lens").z(), partCentroid(camera, "body").z() + 0.05f);  // lens towards +z
    const ShapeInstance& bottle = cachedShape(Category::Bottle, seed);
    EXPECT_GT(partCentroid(bottle, "cap").y(), 0.4f);  // cap on top
    for (Category c : {Category::Bowl, Category::Can}) {
      const ShapeInstance& s = cachedShape(c, seed);
      EXPECT_NEAR(s.metricSize.x(), s.metricSize.z(), 1e-6) << categoryName(c) << " is revolved about y";
    }
  }
}

TEST(DataShapesMesh, MetricSizesAreRealistic) {
  // Height (y) ranges in metres, from the parameter ranges (with the caps, rims and bulges).
  const std::map<Category, std::pair<double, double>> height = {
      {Category::Bottle, {0.16, 0.32}}, {Category::Bowl, {0.015, 0.1}}, {Category::Camera, {0.045, 0.17}},
      {Category::Can, {0.025, 0.23}},   {Category::Laptop, {0.12, 0.42}}, {Category::Mug, {0.075, 0.125}}};
  for (Category c : kCategories)
    for (uint64_t seed : kSeeds) {
      const ShapeInstance& s = cachedShape(c, seed);
      EXPECT_GE(s.metricSize.y(), height.at(c).first) << label(c, seed);
      EXPECT_LE(s.metricSize.y(), height.at(c).second) << label(c, seed);
      EXPECT_NEAR(s.metricScale, s.metricSize.norm(), 1e-6);
    }
}

}  // namespace
}  // namespace dtf
