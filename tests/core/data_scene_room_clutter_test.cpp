// Rooms and clutter (SceneRandomization::room, ::clutter): the clutter pool leaves the plain
// distractors as they were and carries its print per vertex; extra distractors get their own
// ids and never intersect anything; rooms follow from the seed and no room surface comes near
// the table, its objects or any camera position.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/data/random.h"
#include "core/data/scene_camera.h"
#include "core/data/scene_catalog.h"
#include "core/data/scene_clutter.h"
#include "core/data/scene_distractor.h"
#include "core/data/scene_room.h"

namespace dtf {
namespace {

const std::vector<ShapeInstance>& instances() {
  static const std::vector<ShapeInstance> v = [] {
    std::vector<ShapeInstance> out;
    ShapeMeshOptions o;
    o.resolution = 32;
    for (Category c : kCategories) {
      out.push_back(generateShape(c, 91 + categoryId(c), o));
      out.back().name = categoryName(c) + "_0";
    }
    return out;
  }();
  return v;
}

const SceneCatalog& clutterCatalog() {
  static const SceneCatalog c = makeSceneCatalog(instances(), 8, 5, kClutterPoolSize);
  return c;
}

TEST(SceneClutter, PoolKeepsThePlainDistractorsAndPrintsTheClutter) {
  const SceneCatalog plain = makeSceneCatalog(instances(), 8, 5);
  const SceneCatalog& c = clutterCatalog();
  ASSERT_EQ(plain.distractors.size(), 8u);
  ASSERT_EQ(c.distractors.size(), 8u + kClutterPoolSize);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(c.distractors[i].name, plain.distractors[i].name);
    EXPECT_EQ(c.distractors[i].mesh.vertices, plain.distractors[i].mesh.vertices);
    EXPECT_TRUE(c.distractors[i].vertexAlbedo.empty());
  }
  std::set<std::string> kinds;
  for (int i = 8; i < static_cast<int>(c.distractors.size()); ++i) {
    const SceneModel& m = c.distractors[i];
    EXPECT_EQ(m.category, Category::Distractor);
    ASSERT_EQ(m.vertexAlbedo.size(), m.mesh.vertices.size()) << m.name;
    ASSERT_EQ(m.mesh.normals.size(), m.mesh.vertices.size()) << m.name;
    kinds.insert(m.params.at("kind").get<std::string>());
    // Real sizes: the longest side 4-50 cm.
    EXPECT_GT(m.sizeM.maxCoeff(), 0.04) << m.name;
    EXPECT_LT(m.sizeM.maxCoeff(), 0.5) << m.name;
  }
  EXPECT_GE(kinds.size(), 4u);
  // A board's print is black and white: both appear among its vertices.
  for (int i = 8; i < static_cast<int>(c.distractors.size()); ++i) {
    const SceneModel& m = c.distractors[i];
    if (m.params.at("kind") != "board") continue;
    float lo = 1, hi = 0;
    for (const auto& a : m.vertexAlbedo) lo = std::min(lo, a.x()), hi = std::max(hi, a.x());
    EXPECT_LT(lo, 0.1f) << m.name;
    EXPECT_GT(hi, 0.75f) << m.name;
  }
  const SceneCatalog again = makeSceneCatalog(instances(), 8, 5, kClutterPoolSize);
  for (size_t i = 0; i < again.distractors.size(); ++i)
    EXPECT_EQ(again.distractors[i].vertexAlbedo, c.distractors[i].vertexAlbedo);
}

TEST(SceneClutter, ExtraDistractorsHaveTheirOwnIdsAndNeverOverlap) {
  const SceneCatalog& c = clutterCatalog();
  int added = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    Rng layoutRng(seed);
    SceneLayout layout = sampleSceneLayout(c, SceneLayoutOptions(), layoutRng);
    const size_t before = layout.objects.size();
    Rng clutterRng(hashSeeds(seed, 77));
    addSceneClutter(c, SceneClutterOptions(), layout, clutterRng);
    added += static_cast<int>(layout.objects.size() - before);
    for (size_t i = 0; i < layout.objects.size(); ++i) {
      const SceneObject& a = layout.objects[i];
      EXPECT_EQ(a.instanceId, static_cast<int>(i) + 1);
      const SceneModel& ma = sceneModel(c, a);
      EXPECT_NEAR(a.positionM.y() + ma.bottomY * ma.scaleM, 0.0, 1e-9);  // on the table
      if (i >= before) {
        EXPECT_TRUE(a.distractor);
        EXPECT_LE(std::max(std::abs(a.positionM.x()), std::abs(a.positionM.z())) + ma.footprintRadius * ma.scaleM,
                  layout.tableHalfSizeM);
      }
      for (size_t j = 0; j < i; ++j) {
        const SceneObject& b = layout.objects[j];
        const SceneModel& mb = sceneModel(c, b);
        const double d = std::hypot(a.positionM.x() - b.positionM.x(), a.positionM.z() - b.positionM.z());
        EXPECT_GE(d + 1e-9, ma.footprintRadius * ma.scaleM + mb.footprintRadius * mb.scaleM) << seed << " " << i << " " << j;
      }
    }
    // Deterministic: the same streams give the same objects.
    Rng layoutRng2(seed), clutterRng2(hashSeeds(seed, 77));
    SceneLayout again = sampleSceneLayout(c, SceneLayoutOptions(), layoutRng2);
    addSceneClutter(c, SceneClutterOptions(), again, clutterRng2);
    ASSERT_EQ(again.objects.size(), layout.objects.size());
    for (size_t i = 0; i < layout.objects.size(); ++i) {
      EXPECT_EQ(again.objects[i].modelIndex, layout.objects[i].modelIndex);
      EXPECT_EQ(again.objects[i].positionM, layout.objects[i].positionM);
    }
  }
  EXPECT_GE(added, 40 * 3);  // 2-8 tried per scene: most fit
}

TEST(SceneRoom, OffByDefaultAndDeterministic) {
  SceneLayout layout;
  EXPECT_FALSE(layout.room.enabled);
  EXPECT_TRUE(roomSurfaces(layout.room).empty());
  EXPECT_EQ(roomTableTopFactor(layout.room, Eigen::Vector3f(0.1f, 0, 0.2f)), Eigen::Vector3f::Ones());
  SceneLayout a, b;
  Rng ra(9), rb(9);
  sampleSceneRoom(a, 1.1, ra);
  sampleSceneRoom(b, 1.1, rb);
  const auto sa = roomSurfaces(a.room), sb = roomSurfaces(b.room);
  ASSERT_EQ(sa.size(), sb.size());
  for (size_t i = 0; i < sa.size(); ++i) {
    EXPECT_EQ(sa[i].mesh.vertices, sb[i].mesh.vertices);
    EXPECT_EQ(sa[i].albedo, sb[i].albedo);
  }
  EXPECT_EQ(a.table.colorA, b.table.colorA);
}

// Every room triangle lies wholly in one of the half-spaces x >= r, x <= -r, z >= r, z <= -r
// (r = the cameras' reach), or on the floor: then no segment between a camera and a point of the
// table or its objects (all inside |x|, |z| < r, above the floor) can meet it.
TEST(SceneRoom, SurfacesStayBeyondTheTableTheObjectsAndEveryCamera) {
  const SceneCatalog& c = clutterCatalog();
  SceneCameraOptions camera;
  std::set<int> walls, furnitureSurfaces;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    Rng layoutRng(seed), clutterRng(hashSeeds(seed, 1)), roomRng(hashSeeds(seed, 2));
    SceneLayout layout = sampleSceneLayout(c, SceneLayoutOptions(), layoutRng);
    addSceneClutter(c, SceneClutterOptions(), layout, clutterRng);
    const double radius = layoutRadiusM(c, layout);
    const double reach = cameraReachM(radius, camera);
    sampleSceneRoom(layout, reach, roomRng);
    ASSERT_TRUE(layout.room.enabled);
    walls.insert(static_cast<int>(layout.room.walls.size()));
    EXPECT_GT(reach, layout.tableHalfSizeM);
    // Cameras (many views) stand inside the reach.
    Rng viewRng(seed);
    for (int v = 0; v < 200; ++v) {
      const Eigen::Vector3d eye = sampleSceneView(radius, camera, viewRng).cameraCentreWorld();
      EXPECT_LT(std::hypot(eye.x(), eye.z()), reach) << seed;
    }
    const auto surfaces = roomSurfaces(layout.room);
    furnitureSurfaces.insert(static_cast<int>(surfaces.size() - 1 - layout.room.walls.size()));
    for (const auto& s : surfaces) {
      ASSERT_EQ(s.albedo.size(), s.mesh.vertices.size());
      ASSERT_EQ(s.mesh.normals.size(), s.mesh.vertices.size());
      for (const auto& t : s.mesh.triangles) {
        const Eigen::Vector3f p[3] = {s.mesh.vertices[t[0]], s.mesh.vertices[t[1]], s.mesh.vertices[t[2]]};
        auto all = [&](auto pred) { return pred(p[0]) && pred(p[1]) && pred(p[2]); };
        const float r = static_cast<float>(reach) - 1e-5f, fy = static_cast<float>(layout.room.floorY) + 1e-5f;
        const bool outside = all([&](const Eigen::Vector3f& q) { return q.x() >= r; }) ||
                             all([&](const Eigen::Vector3f& q) { return q.x() <= -r; }) ||
                             all([&](const Eigen::Vector3f& q) { return q.z() >= r; }) ||
                             all([&](const Eigen::Vector3f& q) { return q.z() <= -r; }) ||
                             all([&](const Eigen::Vector3f& q) { return q.y() <= fy; });
        ASSERT_TRUE(outside) << "seed " << seed << " triangle at " << p[0].transpose();
        // Gridded for per-vertex shading: no edge longer than 4 cm along an axis.
        for (int k = 0; k < 3; ++k) ASSERT_LE((p[k] - p[(k + 1) % 3]).cwiseAbs().maxCoeff(), 0.0401f);
      }
    }
    // The floor lies below the table's skirt and every object.
    EXPECT_LT(layout.room.floorY, -0.04);
  }
  EXPECT_EQ(walls, (std::set<int>{1, 2, 3}));
  EXPECT_GT(furnitureSurfaces.size(), 1u);
}

}  // namespace
}  // namespace dtf
