// The wide shape families: deterministic, valid canonical shapes (closed, diagonal 1, centred,
// handles on +x, symmetric about y where the category is), ranges that really reach further than
// the classic ones, their own instance names, and an index that rebuilds them; the classic
// families unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>

#include "core/data/instance_set.h"
#include "core/data/metric_shape.h"
#include "core/data/random.h"
#include "core/data/shape_families.h"
#include "core/data/shape_instance.h"
#include "data_shapes_test_util.h"

namespace dtf {
namespace {

template <typename T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

uint64_t meshHash(const TriangleMesh& m) {
  uint64_t h = m.vertices.size();
  for (const auto& v : m.vertices)
    for (int k = 0; k < 3; ++k) {
      uint32_t bits;
      std::memcpy(&bits, &v[k], 4);
      h = hashSeeds(h, bits);
    }
  return h;
}

double param(const ShapeParams& p, const std::string& name) { return shapeParam(p, name); }

// Checks one canonical instance: closed mesh, unit diagonal, centred box, parts on their side.
void expectValid(const ShapeInstance& s, float cell, std::string label) {
  for (const auto& [name, value] : s.params) label += " " + name + "=" + std::to_string(value);
  ASSERT_EQ(test::watertightProblem(s.mesh), "") << label;
  for (const auto& t : s.mesh.triangles) ASSERT_GT(test::triangleArea(s.mesh, t), 1e-14) << label;
  Eigen::AlignedBox3f box;
  for (const auto& v : s.mesh.vertices) box.extend(v);
  // The box of the mesh is the analytic one up to where marching cubes cuts a curved extreme short:
  // half a cell, or a whole one on a bowl's thinnest rims (a round of about one cell's radius).
  const float boxTolerance = (s.category == Category::Bowl ? 1.0f : 0.5f) * cell;
  EXPECT_NEAR(box.sizes().norm(), 1.0f, boxTolerance) << label;
  EXPECT_LT(box.center().norm(), boxTolerance) << label;
  float worst = 0;
  for (float d : evaluateSdf(s, s.mesh.vertices)) worst = std::max(worst, std::abs(d));
  // Cameras (sharp subtracted edges, see data_shapes_sweep_test), laptops opened by as little as
  // 20 degrees (the sharp wedge between lid and base) and jugs (the crease where the handle meets
  // the body) may put an interpolated vertex up to half a cell off; elsewhere a third of a cell.
  const bool sharp = s.category == Category::Camera || s.category == Category::Laptop ||
                     (s.category == Category::Bottle && s.partNames.size() > 2);
  EXPECT_LT(worst, (sharp ? 0.5f : 0.35f) * cell) << label;
  // Handles (mugs, jugs) lie on the +x side.
  for (size_t p = 0; p < s.partNames.size(); ++p) {
    if (s.partNames[p] != "handle") continue;
    int count = 0, onPlusX = 0;
    for (size_t v = 0; v < s.mesh.vertices.size(); ++v)
      if (s.vertexParts[v] == p) ++count, onPlusX += s.mesh.vertices[v].x() > 0;
    EXPECT_GT(count, 0) << label;
    EXPECT_EQ(onPlusX, count) << label;
  }
}

TEST(DataShapesFamilies, ClassicIsUnchanged) {
  // Classic through the families entry points is the classic draw itself...
  for (Category c : kCategories) {
    const ShapeInstance a = generateShape(c, 11, {32}), b = generateShape(c, 11, ShapeFamilies::Classic, {32});
    EXPECT_EQ(a.params, b.params) << categoryName(c);
    EXPECT_TRUE(sameBytes(a.mesh.vertices, b.mesh.vertices)) << categoryName(c);
    EXPECT_EQ(&shapeParamRanges(c, ShapeFamilies::Classic), &shapeParamRanges(c));
  }
  // ...and its shapes are the ones of before the wide families (pinned: the builders of bottle,
  // bowl and can gained branches that a classic parameter set must never enter).
  const std::vector<std::pair<Category, uint64_t>> pinned = {
      {Category::Bottle, 1942933126317652420ULL}, {Category::Bowl, 1356724856031473147ULL}, {Category::Can, 15978550757541257297ULL}, {Category::Mug, 13396676941991445118ULL}};
  for (const auto& [c, hash] : pinned) {
    const ShapeInstance s = generateShape(c, 3, {32});
    EXPECT_EQ(meshHash(s.mesh), hash) << categoryName(c);
  }
  const auto ids = listInstances(Split::Train, InstanceCounts::same(2), 1234);
  EXPECT_EQ(ids[0].name, "bottle_0000");
  EXPECT_EQ(ids[0].families, ShapeFamilies::Classic);
  EXPECT_EQ(ids[0].seed, hashSeeds(1234, 1, 0));
}

TEST(DataShapesFamilies, WideIsDeterministicPerSeed) {
  for (Category c : kCategories) {
    const ShapeInstance a = generateShape(c, 5, ShapeFamilies::Wide, {48});
    const ShapeInstance b = generateShape(c, 5, ShapeFamilies::Wide, {48});
    EXPECT_EQ(a.params, b.params) << categoryName(c);
    EXPECT_TRUE(sameBytes(a.mesh.vertices, b.mesh.vertices)) << categoryName(c);
    EXPECT_TRUE(sameBytes(a.mesh.triangles, b.mesh.triangles)) << categoryName(c);
    const ShapeInstance other = generateShape(c, 6, ShapeFamilies::Wide, {48});
    EXPECT_NE(a.params, other.params) << categoryName(c);
    // Rebuilding from the parameters gives the same shape (what the index and the field read).
    const ShapeInstance again = generateShape(c, a.params, {48});
    EXPECT_TRUE(sameBytes(a.mesh.vertices, again.mesh.vertices)) << categoryName(c);
  }
}

TEST(DataShapesFamilies, WideParametersFollowTheirTable) {
  for (Category c : kCategories) {
    const auto& wide = shapeParamRanges(c, ShapeFamilies::Wide);
    const auto& classic = shapeParamRanges(c);
    // The classic names first, in the classic order, with ranges at least as wide.
    ASSERT_GE(wide.size(), classic.size());
    for (size_t i = 0; i < classic.size(); ++i) {
      EXPECT_EQ(wide[i].name, classic[i].name) << categoryName(c);
      EXPECT_LE(wide[i].lo, classic[i].lo) << categoryName(c) << " " << classic[i].name;
      EXPECT_GE(wide[i].hi, classic[i].hi) << categoryName(c) << " " << classic[i].name;
    }
    Rng rng(9);
    for (int k = 0; k < 300; ++k) {
      const ShapeParams p = sampleShapeParams(c, ShapeFamilies::Wide, rng);
      ASSERT_EQ(p.size(), wide.size());
      for (size_t i = 0; i < p.size(); ++i) {
        EXPECT_EQ(p[i].first, wide[i].name);
        EXPECT_GE(p[i].second, wide[i].lo) << categoryName(c) << " " << wide[i].name;
        EXPECT_LE(p[i].second, wide[i].hi) << categoryName(c) << " " << wide[i].name;
      }
    }
  }
}

// Spread of f over n draws of the category's parameters.
template <typename F>
std::pair<double, double> spread(Category c, ShapeFamilies families, F f, int n = 400) {
  Rng rng(17);
  double lo = 1e9, hi = -1e9;
  for (int k = 0; k < n; ++k) {
    const double v = f(sampleShapeParams(c, families, rng));
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  return {lo, hi};
}

TEST(DataShapesFamilies, WideRangesReachFurther) {
  auto mugAspect = [](const ShapeParams& p) { return param(p, "height") / (2 * param(p, "radius")); };
  const auto mugClassic = spread(Category::Mug, ShapeFamilies::Classic, mugAspect);
  const auto mugWide = spread(Category::Mug, ShapeFamilies::Wide, mugAspect);
  EXPECT_LT(mugWide.first, mugClassic.first - 0.2);  // short wide cups
  EXPECT_GT(mugWide.second, mugClassic.second + 0.3);  // tall cups
  auto handleR = [](const ShapeParams& p) { return param(p, "handle_radius"); };
  EXPECT_LT(spread(Category::Mug, ShapeFamilies::Wide, handleR).first, 0.003);  // thin wire
  EXPECT_GT(spread(Category::Mug, ShapeFamilies::Wide, handleR).second, 0.008);  // thick
  auto canAspect = [](const ShapeParams& p) { return param(p, "aspect"); };
  EXPECT_LT(spread(Category::Can, ShapeFamilies::Wide, canAspect).first, 0.35);
  EXPECT_GT(spread(Category::Can, ShapeFamilies::Wide, canAspect).second, 2.6);
  auto bowlDepth = [](const ShapeParams& p) { return param(p, "depth_ratio"); };
  EXPECT_LT(spread(Category::Bowl, ShapeFamilies::Wide, bowlDepth).first, 0.25);
  EXPECT_GT(spread(Category::Bowl, ShapeFamilies::Wide, bowlDepth).second, 0.95);
  auto angle = [](const ShapeParams& p) { return param(p, "opening_angle"); };
  EXPECT_LT(spread(Category::Laptop, ShapeFamilies::Wide, angle).first, 25);
  EXPECT_GT(spread(Category::Laptop, ShapeFamilies::Wide, angle).second, 155);
  auto cameraDepth = [](const ShapeParams& p) { return param(p, "body_depth_ratio"); };
  EXPECT_GT(spread(Category::Camera, ShapeFamilies::Wide, cameraDepth).second, 0.6);
  // The new parts appear in a fair share of draws.
  auto share = [](Category c, const std::string& name) {
    Rng rng(23);
    int n = 0;
    for (int k = 0; k < 400; ++k) n += param(sampleShapeParams(c, ShapeFamilies::Wide, rng), name) > 0;
    return n / 400.0;
  };
  EXPECT_GT(share(Category::Bottle, "handle_reach"), 0.1);
  EXPECT_GT(share(Category::Bowl, "foot_ring_width"), 0.15);
  EXPECT_GT(share(Category::Bowl, "rim_flare"), 0.2);
  EXPECT_GT(share(Category::Can, "rib_count"), 0.1);
  Rng ovalRng(29);
  int ovals = 0;
  for (int k = 0; k < 400; ++k) ovals += param(sampleShapeParams(Category::Bottle, ShapeFamilies::Wide, ovalRng), "oval_ratio") < 1;
  EXPECT_GT(ovals, 80);
}

TEST(DataShapesFamilies, WideShapesAreValidCanonicalShapes) {
  // The default resolution: the thinnest walls and wires are 1.5 cells there.
  const int resolution = 128;
  const float cell = 1.1f / resolution;
  for (Category c : kCategories)
    for (uint64_t seed = 0; seed < 6; ++seed) {
      const ShapeInstance s = generateShape(c, seed, ShapeFamilies::Wide, {resolution});
      std::string label = categoryName(c) + " wide seed " + std::to_string(seed);
      if (c == Category::Laptop) label += " opened " + std::to_string(shapeParam(s.params, "opening_angle"));
      expectValid(s, cell, label);
    }
}

// Long: many seeds per category, so that every kind and handle style of the wide draw is met.
TEST(LongDataShapesFamiliesSweep, ManyWideSeedsAreValid) {
  const float cell = 1.1f / 128;
  for (Category c : kCategories)
    for (uint64_t seed = 100; seed < 130; ++seed) {
      const ShapeInstance s = generateShape(c, seed, ShapeFamilies::Wide);
      expectValid(s, cell, categoryName(c) + " wide seed " + std::to_string(seed));
    }
}

TEST(DataShapesFamilies, NewPartsAreBuiltAndSymmetricCategoriesStaySo) {
  // One of each new part, from parameter sets that force it.
  Rng rng(31);
  auto forced = [&](Category c, const std::string& name) {
    for (int k = 0; k < 200; ++k) {
      ShapeParams p = sampleShapeParams(c, ShapeFamilies::Wide, rng);
      if (param(p, name) > 0) return p;
    }
    ADD_FAILURE() << "no " << name;
    return ShapeParams{};
  };
  const float cell = 1.1f / 64;
  const ShapeInstance jug = generateShape(Category::Bottle, forced(Category::Bottle, "handle_reach"), {64});
  ASSERT_EQ(jug.partNames.size(), 3u);
  EXPECT_EQ(jug.partNames[2], "handle");
  expectValid(jug, cell, "jug");
  // A jug is wider on the handle side than on the other.
  EXPECT_GT(jug.metricSize.x(), jug.metricSize.z() * 1.05);
  // An oval bottle is thinner along z than across x, and its neck and cap are round again.
  ShapeParams ovalParams;
  for (int k = 0; k < 200 && ovalParams.empty(); ++k) {
    ShapeParams p = sampleShapeParams(Category::Bottle, ShapeFamilies::Wide, rng);
    if (param(p, "oval_ratio") < 0.7 && param(p, "handle_reach") == 0) ovalParams = p;
  }
  ASSERT_FALSE(ovalParams.empty());
  const ShapeInstance oval = generateShape(Category::Bottle, ovalParams, {64});
  expectValid(oval, cell, "oval bottle");
  EXPECT_LT(oval.metricSize.z(), 0.75 * oval.metricSize.x()) << oval.metricSize.transpose() << " oval " << param(ovalParams, "oval_ratio") << " neck "
                                                             << param(ovalParams, "neck_ratio") << " flare " << param(ovalParams, "cap_flare");
  const float yCap = 0.5f * static_cast<float>(oval.metricSize.y() / oval.metricScale) * 0.98f;
  EXPECT_NEAR(oval.sdf(Eigen::Vector3f(0.02f, yCap, 0)), oval.sdf(Eigen::Vector3f(0, yCap, 0.02f)), 1e-5f);
  const ShapeInstance ringBowl = generateShape(Category::Bowl, forced(Category::Bowl, "foot_ring_width"), {64});
  expectValid(ringBowl, cell, "foot-ring bowl");
  // Under the bowl, inside the ring, is air: the recess.
  const float bottom = -0.5f * static_cast<float>(ringBowl.metricSize.y() / ringBowl.metricScale);
  EXPECT_GT(ringBowl.sdf(Eigen::Vector3f(0, bottom + 0.2f * cell, 0)), 0) << "no recess under the foot ring";
  const ShapeInstance flared = generateShape(Category::Bowl, forced(Category::Bowl, "rim_flare"), {64});
  expectValid(flared, cell, "flared bowl");
  const ShapeInstance ribbed = generateShape(Category::Can, forced(Category::Can, "rib_count"), {128});
  expectValid(ribbed, 1.1f / 128, "ribbed can");

  // Without a handle, bottles, bowls and cans are symmetric about y: the SDF is the same at any
  // turn of a point about the axis.
  std::vector<ShapeInstance> symmetric = {ringBowl, flared, ribbed};
  for (uint64_t seed = 0; seed < 16; ++seed) {
    ShapeInstance b = generateShape(Category::Bottle, seed, ShapeFamilies::Wide, {16});
    if (param(b.params, "handle_reach") == 0 && param(b.params, "oval_ratio") == 1) symmetric.push_back(std::move(b));
  }
  ASSERT_GT(symmetric.size(), 4u);
  Rng prng(5);
  for (const auto& s : symmetric)
    for (int i = 0; i < 50; ++i) {
      const Eigen::Vector3f p(prng.uniform(-0.5, 0.5), prng.uniform(-0.5, 0.5), prng.uniform(-0.5, 0.5));
      const float a = static_cast<float>(prng.uniform(0, 2 * M_PI));
      const Eigen::Vector3f q(std::cos(a) * p.x() - std::sin(a) * p.z(), p.y(), std::sin(a) * p.x() + std::cos(a) * p.z());
      EXPECT_NEAR(s.sdf(p), s.sdf(q), 1e-5f) << categoryName(s.category);
    }
}

TEST(DataShapesFamilies, WideInstancesHaveTheirOwnNamesAndIndexEntries) {
  const auto classic = listInstances(Split::Test, InstanceCounts::same(3), 77);
  const auto wide = listInstances(Split::Test, InstanceCounts::same(3), 77, ShapeFamilies::Wide);
  ASSERT_EQ(classic.size(), wide.size());
  std::set<std::string> names;
  std::set<uint64_t> seeds;
  for (const auto& id : classic) names.insert(id.name), seeds.insert(id.seed);
  for (const auto& id : wide) {
    EXPECT_EQ(id.families, ShapeFamilies::Wide);
    EXPECT_TRUE(names.insert(id.name).second) << id.name;
    EXPECT_TRUE(seeds.insert(id.seed).second) << id.name;
  }
  EXPECT_EQ(wide[0].name, "bottle_w8000");

  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "dtf_wide_families_set";
  std::filesystem::remove_all(dir);
  InstanceSetOptions o;
  o.mesh.resolution = 16;
  o.sdfSamples = false;
  o.families = ShapeFamilies::Wide;
  writeInstanceSet(dir, Split::Val, InstanceCounts::same(1), 77, o);
  InstanceSetOptions classicOptions = o;
  classicOptions.families = ShapeFamilies::Classic;
  writeInstanceSet(dir, Split::Train, InstanceCounts::same(1), 77, classicOptions);
  const auto records = readInstanceIndex(dir);
  ASSERT_EQ(records.size(), 2u * kNumCategories);
  for (const auto& r : records) {
    const bool isWide = r.split == Split::Val;
    EXPECT_EQ(r.families, isWide ? ShapeFamilies::Wide : ShapeFamilies::Classic) << r.name;
    EXPECT_EQ(r.params.size(), shapeParamRanges(r.category, r.families).size()) << r.name;
    EXPECT_EQ(r.name.find("_w") != std::string::npos, isWide) << r.name;
    // The recorded parameters rebuild the instance (the field's thin-part check does this).
    const ShapeInstance s = generateShape(r.category, r.params, {16});
    EXPECT_NEAR(s.metricScale, r.metricScale, 1e-9) << r.name;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace dtf
