// Same seed, same bytes; different seeds, different shapes; disjoint splits; parameters in range.
#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "core/common/error.h"
#include "core/data/instance_set.h"
#include "core/data/random.h"
#include "core/data/shape_instance.h"

namespace dtf {
namespace {

template <typename T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

TEST(DataShapesDeterminism, SameSeedGivesIdenticalMeshAndSdf) {
  for (Category c : kCategories) {
    ShapeInstance a = generateShape(c, 5, {64}), b = generateShape(c, 5, {64});
    EXPECT_EQ(a.params, b.params);
    EXPECT_TRUE(sameBytes(a.mesh.vertices, b.mesh.vertices)) << categoryName(c);
    EXPECT_TRUE(sameBytes(a.mesh.triangles, b.mesh.triangles)) << categoryName(c);
    EXPECT_TRUE(sameBytes(a.mesh.normals, b.mesh.normals)) << categoryName(c);
    EXPECT_TRUE(sameBytes(a.vertexParts, b.vertexParts)) << categoryName(c);
    EXPECT_EQ(a.sdf(Eigen::Vector3f(0.1f, 0.2f, -0.3f)), b.sdf(Eigen::Vector3f(0.1f, 0.2f, -0.3f)));
    ShapeInstance other = generateShape(c, 6, {64});
    EXPECT_NE(a.params, other.params) << categoryName(c);
    EXPECT_FALSE(sameBytes(a.mesh.vertices, other.mesh.vertices)) << categoryName(c);
  }
}

TEST(DataShapesDeterminism, RandomStreamIsFixed) {
  // The conversions are ours, so these values hold with any standard library.
  Rng rng(42);
  const uint64_t first = rng.nextU64();
  Rng again(42);
  EXPECT_EQ(again.nextU64(), first);
  Rng u(1);
  double sum = 0, sumSq = 0;
  for (int i = 0; i < 20000; ++i) {
    double x = u.uniform();
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
    double g = u.normal();
    sum += g;
    sumSq += g * g;
  }
  EXPECT_NEAR(sum / 20000, 0.0, 0.03);
  EXPECT_NEAR(sumSq / 20000, 1.0, 0.04);
  EXPECT_NE(hashSeeds(1, 2, 3), hashSeeds(1, 3, 2));
}

TEST(DataShapesParams, DrawsLieInTheirRangesAndRebuildTheSameShape) {
  for (Category c : kCategories) {
    Rng rng(3);
    ShapeParams p = sampleShapeParams(c, rng);
    const auto& ranges = shapeParamRanges(c);
    ASSERT_EQ(p.size(), ranges.size());
    for (size_t i = 0; i < p.size(); ++i) {
      EXPECT_EQ(p[i].first, ranges[i].name);
      EXPECT_GE(p[i].second, ranges[i].lo);
      EXPECT_LE(p[i].second, ranges[i].hi);
    }
    ShapeInstance bySeed = generateShape(c, 77, {32});
    ShapeInstance byParams = generateShape(c, bySeed.params, {32});
    EXPECT_TRUE(sameBytes(bySeed.mesh.vertices, byParams.mesh.vertices)) << categoryName(c);
    ShapeParams missing(bySeed.params.begin() + 1, bySeed.params.end());
    EXPECT_THROW(generateShape(c, missing, {32}), InputError) << categoryName(c);
  }
  EXPECT_THROW(shapeParamRanges(Category::Distractor), std::invalid_argument);
}

TEST(DataShapesSplits, TrainValTestAreDisjoint) {
  const InstanceCounts counts = InstanceCounts::same(50);
  std::set<std::string> names;
  std::set<uint64_t> seeds;
  std::set<ShapeParams> params;
  size_t total = 0;
  for (Split split : {Split::Train, Split::Val, Split::Test}) {
    std::vector<InstanceId> ids = listInstances(split, counts, 1234);
    ASSERT_EQ(ids.size(), 300u);
    for (const auto& id : ids) {
      EXPECT_EQ(id.split, split);
      names.insert(id.name);
      seeds.insert(id.seed);
      Rng rng(hashSeeds(id.seed, 0x5ba9e5ULL));  // as generateShape draws them
      params.insert(sampleShapeParams(id.category, rng));
    }
    total += ids.size();
    // Same set seed, same list; a larger count only appends.
    std::vector<InstanceId> more = listInstances(split, InstanceCounts::same(60), 1234);
    EXPECT_EQ(more[0].name, ids[0].name);
    EXPECT_EQ(more[0].seed, ids[0].seed);
  }
  EXPECT_EQ(names.size(), total);
  EXPECT_EQ(seeds.size(), total);
  EXPECT_EQ(params.size(), total);
  EXPECT_EQ(listInstances(Split::Test, counts, 1234)[0].name, "bottle_8000");
  EXPECT_EQ(listInstances(Split::Train, counts, 1234)[50].name, "bowl_0000");
  EXPECT_NE(listInstances(Split::Train, counts, 1)[0].seed, listInstances(Split::Train, counts, 2)[0].seed);
  EXPECT_THROW(listInstances(Split::Val, InstanceCounts::same(2001), 1), InputError);
  EXPECT_THROW(listInstances(Split::Train, InstanceCounts::same(-1), 1), InputError);
  EXPECT_EQ(splitFromName("val"), Split::Val);
  EXPECT_FALSE(splitFromName("validation").has_value());
}

}  // namespace
}  // namespace dtf
