// Scene layouts: objects stand on the table, never intersect, are balanced over the categories,
// the camera looks at the table from the written ranges, and everything follows from the seed.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <numeric>

#include "core/data/random.h"
#include "core/data/scene_camera.h"
#include "core/data/scene_catalog.h"
#include "core/data/scene_mesh_refine.h"

namespace dtf {
namespace {

const std::vector<ShapeInstance>& instances() {
  static const std::vector<ShapeInstance> v = [] {
    std::vector<ShapeInstance> out;
    ShapeMeshOptions o;
    o.resolution = 32;
    for (Category c : kCategories)
      for (int k = 0; k < 2; ++k) {
        out.push_back(generateShape(c, 77 + 10 * categoryId(c) + k, o));
        out.back().name = categoryName(c) + "_" + std::to_string(k);
      }
    return out;
  }();
  return v;
}

const SceneCatalog& catalog() {
  static const SceneCatalog c = makeSceneCatalog(instances(), 8, 5);
  return c;
}

Eigen::Vector3d worldPoint(const SceneModel& m, const SceneObject& o, const Eigen::Vector3f& p) {
  return objectToWorldRotation(o) * (m.scaleM * p.cast<double>()) + o.positionM;
}

TEST(SceneLayout, ObjectsStandOnTheTableAndNeverIntersect) {
  int pairs = 0;
  for (int seed = 0; seed < 40; ++seed) {
    Rng rng(seed);
    const SceneLayout layout = sampleSceneLayout(catalog(), {}, rng);
    ASSERT_GE(layout.objects.size(), 1u);
    for (size_t i = 0; i < layout.objects.size(); ++i) {
      const SceneObject& a = layout.objects[i];
      EXPECT_EQ(a.instanceId, static_cast<int>(i) + 1);
      const SceneModel& ma = sceneModel(catalog(), a);
      double lowest = 1e9;
      for (const auto& v : ma.mesh.vertices) lowest = std::min(lowest, worldPoint(ma, a, v).y());
      EXPECT_NEAR(lowest, 0.0, 1e-6);
      for (size_t j = 0; j < layout.objects.size(); ++j) {
        if (i == j) continue;
        const SceneObject& b = layout.objects[j];
        const SceneModel& mb = sceneModel(catalog(), b);
        // Every vertex of a lies outside b: beyond b's footprint cylinder, and, for category
        // instances, outside b's solid by its own SDF.
        const double radius = mb.footprintRadius * mb.scaleM;
        for (const auto& v : ma.mesh.vertices) {
          const Eigen::Vector3d p = worldPoint(ma, a, v);
          ASSERT_GT(std::hypot(p.x() - b.positionM.x(), p.z() - b.positionM.z()), radius);
        }
        if (!b.distractor) {
          const ShapeInstance& sb = instances()[b.modelIndex];
          for (size_t k = 0; k < ma.mesh.vertices.size(); k += 7) {
            const Eigen::Vector3d p = worldPoint(ma, a, ma.mesh.vertices[k]);
            const Eigen::Vector3d q = objectToWorldRotation(b).transpose() * (p - b.positionM) / mb.scaleM;
            ASSERT_GT(sb.sdf(q.cast<float>()), 0.0f);
          }
        }
        ++pairs;
      }
    }
  }
  EXPECT_GT(pairs, 100);
}

TEST(SceneLayout, SameSeedSameLayoutAndCategoriesAreBalanced) {
  std::vector<int> perCategory(kNumCategories, 0);
  int distractors = 0;
  for (int seed = 0; seed < 200; ++seed) {
    Rng a(seed), b(seed);
    const SceneLayout la = sampleSceneLayout(catalog(), {}, a), lb = sampleSceneLayout(catalog(), {}, b);
    ASSERT_EQ(la.objects.size(), lb.objects.size());
    for (size_t i = 0; i < la.objects.size(); ++i) {
      EXPECT_EQ(la.objects[i].positionM, lb.objects[i].positionM);
      EXPECT_EQ(la.objects[i].yawRad, lb.objects[i].yawRad);
      if (la.objects[i].distractor) ++distractors;
      else ++perCategory[categoryIndex(sceneModel(catalog(), la.objects[i]).category)];
    }
  }
  const int total = std::accumulate(perCategory.begin(), perCategory.end(), 0);
  for (int n : perCategory) EXPECT_NEAR(n, total / 6.0, 0.25 * total / 6.0);
  EXPECT_GT(distractors, 50);
}

TEST(SceneLayout, ZeroObjectsIsAValidLayout) {
  SceneLayoutOptions o;
  o.minObjects = o.maxObjects = 0;
  o.minDistractors = o.maxDistractors = 0;
  Rng rng(3);
  EXPECT_TRUE(sampleSceneLayout(catalog(), o, rng).objects.empty());
  SceneCatalog empty;
  Rng rng2(3);
  EXPECT_TRUE(sampleSceneLayout(empty, o, rng2).objects.empty());
}

TEST(SceneCamera, LooksAtTheTableFromTheWrittenRanges) {
  const SceneCameraOptions o;
  for (int seed = 0; seed < 200; ++seed) {
    Rng rng(seed);
    const SceneView v = sampleSceneView(0.1, o, rng);
    EXPECT_GE(v.elevationDeg, o.minElevationDeg);
    EXPECT_LE(v.elevationDeg, o.maxElevationDeg);
    EXPECT_GE(v.distanceM, o.minDistanceM);
    EXPECT_LE(v.distanceM, o.maxDistanceM);
    // A rotation; no roll (camera x stays horizontal); the table centre projects near the middle.
    EXPECT_NEAR((v.worldToCameraR * v.worldToCameraR.transpose() - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
    EXPECT_NEAR(v.worldToCameraR.determinant(), 1, 1e-12);
    EXPECT_NEAR(v.worldToCameraR.row(0).y(), 0, 1e-12);
    const Eigen::Vector3d c = v.worldToCameraR * Eigen::Vector3d::Zero() + v.worldToCameraT;
    const Eigen::Vector2d px = v.intrinsics.project(c);
    EXPECT_NEAR(px.x(), 319.5, 120);
    EXPECT_NEAR(px.y(), 239.5, 120);
    // The camera is above the table.
    EXPECT_GT(v.cameraCentreWorld().y(), 0.1);
  }
}

TEST(SceneMeshRefine, SplitsLongEdgesWithoutCracks) {
  TriangleMesh box;
  box.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  box.triangles = {{0, 1, 2}, {0, 2, 3}};
  const TriangleMesh r = refineMeshEdges(box, 0.2f);
  double area = 0;
  std::map<std::pair<int, int>, int> edgeUse;
  for (const auto& t : r.triangles) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE((r.vertices[t[k]] - r.vertices[t[(k + 1) % 3]]).norm(), 0.2f + 1e-6f);
      const int a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
      ++edgeUse[{a, b}];
    }
    const Eigen::Vector3f n = (r.vertices[t[1]] - r.vertices[t[0]]).cross(r.vertices[t[2]] - r.vertices[t[0]]);
    EXPECT_GT(n.z(), 0);  // winding kept
    area += 0.5 * n.norm();
  }
  EXPECT_NEAR(area, 1.0, 1e-5);
  // Conforming: every interior edge is shared by exactly two triangles, the rest lie on the border.
  int border = 0;
  for (const auto& [e, n] : edgeUse) {
    EXPECT_LE(n, 2);
    border += n == 1;
  }
  double borderLength = 0;
  for (const auto& [e, n] : edgeUse)
    if (n == 1) borderLength += (r.vertices[e.first] - r.vertices[e.second]).norm();
  EXPECT_NEAR(borderLength, 4.0, 1e-5);  // a T-junction would leave extra border edges
  EXPECT_GT(border, 0);
}

}  // namespace
}  // namespace dtf
