// The appearance randomisation: per-seed determinism, prints and materials that change the
// albedo and the highlight, colour temperature, the main light's hard cast shadows, and the plain
// generator's shading left bit for bit as it was.
#include <gtest/gtest.h>

#include <cmath>

#include "core/data/random.h"
#include "core/data/scene_appearance_randomizer.h"
#include "core/data/scene_catalog.h"
#include "core/data/scene_shading.h"
#include "core/data/scene_shadows.h"
#include "core/data/scene_table.h"

namespace dtf {
namespace {

const SceneCatalog& catalog() {
  static const SceneCatalog c = [] {
    std::vector<ShapeInstance> shapes;
    ShapeMeshOptions o;
    o.resolution = 32;
    for (Category cat : kCategories) {
      shapes.push_back(generateShape(cat, 31 + categoryId(cat), o));
      shapes.back().name = categoryName(cat);
    }
    return makeSceneCatalog(shapes, 4, 9);
  }();
  return c;
}

SceneLayout plainLayout(std::uint64_t seed) {
  Rng rng(seed);
  return sampleSceneLayout(catalog(), {}, rng);
}

bool sameAppearance(const ObjectAppearance& a, const ObjectAppearance& b) {
  return a.baseColor == b.baseColor && a.accentColor == b.accentColor && a.pattern == b.pattern &&
         a.specular == b.specular && a.shininess == b.shininess && a.label == b.label && a.logo == b.logo &&
         a.noiseSeed == b.noiseSeed && a.paperColor == b.paperColor && a.tint == b.tint;
}

TEST(AppearanceRandomizer, DeterministicPerSeedAndDifferentAcrossSeeds) {
  SceneLayout a = plainLayout(4), b = plainLayout(4), c = plainLayout(4);
  const SceneLayout plain = plainLayout(4);
  randomizeAppearance(a, catalog(), 123);
  randomizeAppearance(b, catalog(), 123);
  randomizeAppearance(c, catalog(), 124);
  ASSERT_FALSE(a.objects.empty());
  bool differs = false, changed = false;
  for (size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_TRUE(sameAppearance(a.objects[i].appearance, b.objects[i].appearance));
    differs |= !sameAppearance(a.objects[i].appearance, c.objects[i].appearance);
    changed |= !sameAppearance(a.objects[i].appearance, plain.objects[i].appearance);
    // Only the look changes: positions, models and ids are the layout's.
    EXPECT_EQ(a.objects[i].positionM, plain.objects[i].positionM);
    EXPECT_EQ(a.objects[i].modelIndex, plain.objects[i].modelIndex);
    EXPECT_EQ(a.objects[i].instanceId, plain.objects[i].instanceId);
  }
  EXPECT_TRUE(differs);
  EXPECT_TRUE(changed);
  EXPECT_EQ(a.light.towardsLight, b.light.towardsLight);
  EXPECT_EQ(a.light.extraLights.size(), b.light.extraLights.size());
  EXPECT_NE(a.light.towardsLight, c.light.towardsLight);
  EXPECT_TRUE(a.light.castShadows);
}

TEST(AppearanceRandomizer, LightsAreOneToThreeAndTheMainOneIsStrongest) {
  int counts[4] = {0, 0, 0, 0};
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    Rng rng(seed);
    const SceneLight l = sampleRandomizedLight(rng);
    ASSERT_LE(l.extraLights.size(), 2u);
    ++counts[1 + l.extraLights.size()];
    EXPECT_NEAR(l.towardsLight.norm(), 1.0, 1e-9);
    EXPECT_GT(l.towardsLight.y(), std::sin(11.0 * M_PI / 180.0));
    for (const auto& e : l.extraLights) EXPECT_LT(e.intensity, l.diffuse);
  }
  EXPECT_GT(counts[1], 0);
  EXPECT_GT(counts[2], 0);
  EXPECT_GT(counts[3], 0);
}

TEST(AppearanceRandomizer, ColourTemperature) {
  const Eigen::Vector3f warm = colorTemperatureRgb(2700), cool = colorTemperatureRgb(6500);
  EXPECT_FLOAT_EQ(warm.maxCoeff(), 1.0f);
  EXPECT_FLOAT_EQ(cool.maxCoeff(), 1.0f);
  EXPECT_GT(warm.x() / warm.z(), 2.0f * cool.x() / cool.z());  // far redder
  EXPECT_LT(warm.z(), 0.5f);
  EXPECT_GT(cool.minCoeff(), 0.9f);  // 6500 K is nearly white
  // Monotone: blue grows with temperature.
  EXPECT_LT(colorTemperatureRgb(3500).z(), colorTemperatureRgb(5000).z());
}

// The plain path pinned: these are the values shadePoint gave before the randomised lighting.
TEST(AppearanceRandomizer, DefaultLightShadesAsThePlainGenerator) {
  const SceneLight l;
  const Eigen::Vector3f c1 = shadePoint({0.5f, 0.4f, 0.3f}, {0, 0, 0}, {0, 1, 0}, l, {0.3, 1.0, 0.2}, 0.3f);
  EXPECT_EQ(c1, Eigen::Vector3f(0.543391168f, 0.437837094f, 0.33228305f));
  const Eigen::Vector3d n2 = Eigen::Vector3d(1, 0.5, -0.2).normalized();
  const Eigen::Vector3f c2 = shadePoint({0.2f, 0.7f, 0.9f}, {0.1, 0.05, 0}, n2, l, {1.0, 0.6, -0.5}, 0.45f);
  EXPECT_EQ(c2, Eigen::Vector3f(0.159784198f, 0.551245809f, 0.707830429f));
  // The material overload at the defaults is the same function.
  ShadingMaterial m;
  m.specular = 0.45f;
  EXPECT_EQ(shadePoint({0.2f, 0.7f, 0.9f}, {0.1, 0.05, 0}, n2, l, {1.0, 0.6, -0.5}, m), c2);
  // A default appearance's albedo is the pattern's, untouched by the new layers.
  ObjectAppearance plain;
  plain.pattern = SurfacePattern::Bands;
  ObjectAppearance labelled = plain;
  labelled.label = ObjectAppearance::LabelShape::Wrapped;
  labelled.labelLow = -0.5f;
  labelled.labelHigh = 0.5f;
  const Eigen::Vector3f p(0.3f, 0.1f, 0.0f);
  EXPECT_NE(albedoAt(plain, p), albedoAt(labelled, p));
}

TEST(AppearanceRandomizer, WarmLightAndExtraLightsColourTheShading) {
  SceneLight warm;
  warm.color = colorTemperatureRgb(2700);
  const Eigen::Vector3f grey(0.5f, 0.5f, 0.5f);
  const Eigen::Vector3f c = shadePoint(grey, {0, 0, 0}, {0, 1, 0}, warm, {0, 1, 1}, ShadingMaterial{});
  EXPECT_GT(c.x(), c.z() + 0.1f);
  SceneLight two;
  DirectionalLight e;
  e.towardsLight = Eigen::Vector3d(-0.5, 0.8, 0.3).normalized();
  e.intensity = 0.3;
  two.extraLights.push_back(e);
  const Eigen::Vector3f one = shadePoint(grey, {0, 0, 0}, {0, 1, 0}, SceneLight{}, {0, 1, 1}, ShadingMaterial{});
  EXPECT_GT(shadePoint(grey, {0, 0, 0}, {0, 1, 0}, two, {0, 1, 1}, ShadingMaterial{}).x(), one.x() + 0.05f);
}

TEST(AppearanceRandomizer, SharperMaterialsHaveNarrowerHighlights) {
  const SceneLight l;  // towards (0.3, 1, 0.2)
  const Eigen::Vector3f grey(0.3f, 0.3f, 0.3f);
  const Eigen::Vector3d n(0, 1, 0), l0 = l.towardsLight;
  // Mirror direction of the light about n: the highlight's peak; a little off it, the sharp
  // glaze has lost more of its highlight than the plastic.
  const Eigen::Vector3d mirror(-l0.x(), l0.y(), -l0.z());
  const Eigen::Vector3d off = (mirror + Eigen::Vector3d(0.15, 0, 0)).normalized();
  ShadingMaterial plastic, glaze;
  plastic.specular = glaze.specular = 0.5f;
  glaze.shininess = 300.0f;
  const auto at = [&](const ShadingMaterial& m, const Eigen::Vector3d& dir) {
    return shadePoint(grey, {0, 0, 0}, n, l, 3.0 * dir, m).x();
  };
  EXPECT_NEAR(at(plastic, mirror), at(glaze, mirror), 1e-5);
  EXPECT_GT(at(plastic, off), at(glaze, off) + 0.05f);
  // A metal highlight takes the albedo's colour.
  ShadingMaterial metal = plastic;
  metal.metallic = true;
  const Eigen::Vector3f gold = shadePoint({0.8f, 0.6f, 0.2f}, {0, 0, 0}, n, l, 3.0 * mirror, metal);
  const Eigen::Vector3f white = shadePoint({0.8f, 0.6f, 0.2f}, {0, 0, 0}, n, l, 3.0 * mirror, plastic);
  EXPECT_LT(gold.z(), white.z() - 0.1f);
}

// A one-object catalog: a 10 cm cube held 20 cm above the table centre.
SceneCatalog cubeCatalog() {
  SceneCatalog c;
  SceneModel m;
  m.name = "cube";
  m.category = Category::Distractor;
  const float h = 0.5f / std::sqrt(3.0f);
  for (int i = 0; i < 8; ++i) m.mesh.vertices.emplace_back(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.mesh.triangles.emplace_back(f[0], f[1], f[2]);
    m.mesh.triangles.emplace_back(f[0], f[2], f[3]);
  }
  for (const auto& v : m.mesh.vertices) m.mesh.normals.push_back(v.normalized());
  m.scaleM = 0.1 * std::sqrt(3.0);
  measureSceneModel(m);
  c.distractors.push_back(m);
  return c;
}

TEST(AppearanceRandomizer, ObjectsCastHardShadowsOnTheTableWhenAsked) {
  const SceneCatalog c = cubeCatalog();
  SceneLayout layout;
  SceneObject o;
  o.distractor = true;
  o.positionM = {0.0, 0.2, 0.0};
  layout.objects.push_back(o);
  layout.light.towardsLight = Eigen::Vector3d(0.0, 1.0, 0.0);  // straight overhead
  const TriangleMesh table = makeTableMesh(0.3, 30);  // 2 cm cells
  int under = -1, beside = -1;
  for (int i = 0; i < static_cast<int>(table.vertices.size()); ++i) {
    const Eigen::Vector3f& v = table.vertices[i];
    if (v.y() != 0.0f) continue;
    if (std::abs(v.x()) < 1e-4f && std::abs(v.z()) < 1e-4f) under = i;
    if (std::abs(v.x() - 0.2f) < 1e-4f && std::abs(v.z()) < 1e-4f) beside = i;
  }
  ASSERT_GE(under, 0);
  ASSERT_GE(beside, 0);

  const SceneShadowMaps off = castSceneShadows(c, layout, table);
  EXPECT_TRUE(off.table.empty());
  layout.light.castShadows = true;
  const SceneShadowMaps on = castSceneShadows(c, layout, table);
  ASSERT_EQ(on.table.size(), table.vertices.size());
  EXPECT_EQ(on.table[under], 0.0f);
  EXPECT_EQ(on.table[beside], 1.0f);
  // Four rays a vertex soften the edge: at x = 4 cm (the cube ends at 5 cm) with a 4 cm
  // spacing, two of them pass beside the cube.
  int edge = -1;
  for (int i = 0; i < static_cast<int>(table.vertices.size()); ++i)
    if (table.vertices[i].y() == 0.0f && std::abs(table.vertices[i].x() - 0.04f) < 1e-4f && std::abs(table.vertices[i].z()) < 1e-4f)
      edge = i;
  ASSERT_GE(edge, 0);
  EXPECT_EQ(on.table[edge], 0.0f);
  EXPECT_EQ(castSceneShadows(c, layout, table, 0.04f).table[edge], 0.5f);
  // A light of some size: a vertex 1 cm beside the cube's footprint is in its penumbra (the two
  // rays aimed at the far side of the light's disc pass under the cube, 15 cm up), lit by a
  // point light.
  int penumbra = -1;
  for (int i = 0; i < static_cast<int>(table.vertices.size()); ++i)
    if (table.vertices[i].y() == 0.0f && std::abs(table.vertices[i].x() - 0.06f) < 1e-4f && std::abs(table.vertices[i].z()) < 1e-4f)
      penumbra = i;
  ASSERT_GE(penumbra, 0);
  EXPECT_EQ(castSceneShadows(c, layout, table, 1e-4f).table[penumbra], 1.0f);
  SceneLayout wide = layout;
  wide.light.lightRadiusRad = 0.28;  // tan / sqrt(2) = 0.2: 3 cm sideways at 15 cm
  EXPECT_EQ(castSceneShadows(c, wide, table, 1e-4f).table[penumbra], 0.5f);
  EXPECT_EQ(castSceneShadows(c, wide, table, 1e-4f).table[under], 0.0f);
  // The shaded colour: darker in the shadow, as before without it.
  const Eigen::Vector3f albedo(0.6f, 0.5f, 0.4f);
  const Eigen::Vector3d p = table.vertices[under].cast<double>(), n(0, 1, 0), eye(0.5, 0.5, 0.5);
  const Eigen::Vector3f lit = shadePoint(albedo, p, n, layout.light, eye, ShadingMaterial{}, 1.0f);
  const Eigen::Vector3f dark = shadePoint(albedo, p, n, layout.light, eye, ShadingMaterial{}, on.table[under]);
  EXPECT_LT(dark.x(), 0.6f * lit.x());

  // A light from the side moves the shadow: the vertex under the cube is lit, one beyond it is not.
  layout.light.towardsLight = Eigen::Vector3d(-1.0, 1.0, 0.0).normalized();
  const SceneShadowMaps side = castSceneShadows(c, layout, table);
  EXPECT_EQ(side.table[under], 1.0f);
  EXPECT_EQ(side.table[beside], 0.0f);
}

TEST(AppearanceRandomizer, ObjectsShadowEachOtherButNotThemselves) {
  const SceneCatalog c = cubeCatalog();
  SceneLayout layout;
  SceneObject low, high;
  low.distractor = high.distractor = true;
  low.positionM = {0.0, 0.05, 0.0};
  high.positionM = {0.0, 0.3, 0.0};
  high.instanceId = 2;
  layout.objects = {low, high};
  layout.light.towardsLight = Eigen::Vector3d(0.0, 1.0, 0.0);
  layout.light.castShadows = true;
  const SceneShadowCaster caster(c, layout);
  const std::vector<float> lowLit = caster.objectLit(0), highLit = caster.objectLit(1);
  const auto& verts = c.distractors[0].mesh.vertices;
  for (size_t i = 0; i < verts.size(); ++i) {
    if (verts[i].y() < 0) continue;  // faces away from the light: lit by definition
    EXPECT_EQ(lowLit[i], 0.0f) << i;  // under the high cube
    EXPECT_EQ(highLit[i], 1.0f) << i;
  }
}

TEST(AppearanceRandomizer, LabelsPrintTextAndLogos) {
  Rng rng(7);
  int labelled = 0, metal = 0;
  for (int k = 0; k < 200; ++k) {
    const ObjectAppearance a = sampleRandomizedAppearance(Category::Can, rng);
    labelled += a.label != ObjectAppearance::LabelShape::None;
    metal += a.metallic;
  }
  EXPECT_GT(labelled, 100);
  EXPECT_GT(metal, 50);

  // A full wrapped label: ink and paper both appear along its rows, and the logo's colour at its
  // centre.
  ObjectAppearance a;
  a.label = ObjectAppearance::LabelShape::Wrapped;
  a.labelLow = -0.2f;
  a.labelHigh = 0.2f;
  a.labelCentre = 0.0f;
  a.labelHalf = 0.5f;
  a.paperColor = {1, 1, 1};
  a.inkColor = {0, 0, 0};
  a.logoColor = {1, 0, 0};
  a.logo = ObjectAppearance::LogoShape::Disc;
  a.logoU = 0.3f;
  a.logoV = 0.0f;
  a.logoSize = 0.06f;
  a.noiseSeed = 3;
  int ink = 0, paper = 0, logo = 0;
  for (int i = 0; i < 400; ++i)
    for (int j = 0; j < 40; ++j) {
      const float turn = i / 400.0f, y = -0.2f + 0.4f * (j + 0.5f) / 40.0f;
      const Eigen::Vector3f p(0.4f * std::cos(2 * float(M_PI) * turn), y, 0.4f * std::sin(2 * float(M_PI) * turn));
      const Eigen::Vector3f c = albedoAt(a, p);
      if (c.maxCoeff() < 0.15f) ++ink;
      else if (c.minCoeff() > 0.85f) ++paper;
      else if (c.x() > 0.85f && c.y() < 0.15f) ++logo;
    }
  EXPECT_GT(ink, 400 * 40 / 10);
  EXPECT_GT(paper, 400 * 40 / 3);
  EXPECT_GT(logo, 0);
  const float turnOfLogo = a.logoU / (2.0f * float(M_PI) * 0.35f);
  const Eigen::Vector3f atLogo(0.4f * std::cos(2 * float(M_PI) * turnOfLogo), 0.0f,
                               0.4f * std::sin(2 * float(M_PI) * turnOfLogo));
  EXPECT_GT(albedoAt(a, atLogo).x(), 0.85f);
  EXPECT_LT(albedoAt(a, atLogo).y(), 0.15f);
}

TEST(AppearanceRandomizer, ScannedColoursReplaceThePattern) {
  SceneModel m = cubeCatalog().distractors[0];
  ObjectAppearance a;
  a.pattern = SurfacePattern::Checker;
  const std::vector<Eigen::Vector3f> patterned = objectAlbedo(m, a);
  m.vertexAlbedo.assign(m.mesh.vertices.size(), Eigen::Vector3f(0.2f, 0.4f, 0.6f));
  EXPECT_EQ(objectAlbedo(m, a)[3], Eigen::Vector3f(0.2f, 0.4f, 0.6f));
  a.tint = {1.1f, 1.0f, 0.9f};
  EXPECT_NEAR(objectAlbedo(m, a)[3].x(), 0.22f, 1e-6);
  EXPECT_NE(patterned[3], Eigen::Vector3f(0.2f, 0.4f, 0.6f));
}

}  // namespace
}  // namespace dtf
