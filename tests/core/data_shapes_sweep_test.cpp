// Long: many seeds per category, so that the whole parameter space (every corner of the ranges,
// not just the seeds of the fast tests) gives closed, non-degenerate meshes that match the SDF.
#include <gtest/gtest.h>

#include "core/data/random.h"
#include "core/data/shape_instance.h"
#include "data_shapes_test_util.h"

namespace dtf {
namespace {

TEST(LongDataShapesSweep, ManySeedsAreWatertightAndMatchTheirSdf) {
  const float cell = 1.1f / 128;
  for (Category c : kCategories)
    for (uint64_t seed = 100; seed < 140; ++seed) {
      const ShapeInstance s = generateShape(c, seed);
      const std::string label = categoryName(c) + " seed " + std::to_string(seed);
      ASSERT_EQ(test::watertightProblem(s.mesh), "") << label;
      for (const auto& t : s.mesh.triangles) ASSERT_GT(test::triangleArea(s.mesh, t), 1e-14) << label;
      float worst = 0;
      for (float d : evaluateSdf(s, s.mesh.vertices)) worst = std::max(worst, std::abs(d));
      // Cameras have sharp subtracted edges (the lens recess, the viewfinder bevel) where the SDF
      // of max(a, -b) is below the true distance on one side, so the linearly interpolated vertex
      // may sit up to half a cell off; elsewhere a third of a cell (see data_shapes_mesh_test).
      EXPECT_LT(worst, (c == Category::Camera ? 0.5f : 0.35f) * cell) << label;
      Eigen::AlignedBox3f box;
      for (const auto& v : s.mesh.vertices) box.extend(v);
      EXPECT_NEAR(box.sizes().norm(), 1.0f, 0.5f * cell) << label;
      // A few sign checks against the mesh.
      Rng rng(seed);
      for (int i = 0; i < 20; ++i) {
        size_t v = rng.below(s.mesh.vertices.size());
        Eigen::Vector3f p = s.mesh.vertices[v] + s.mesh.normals[v] * static_cast<float>(rng.uniform(-0.03, 0.03));
        float d = s.sdf(p);
        if (std::abs(d) < cell) continue;
        EXPECT_EQ(d < 0, test::insideMesh(s.mesh, p)) << label << " at " << p.transpose();
      }
    }
}

}  // namespace
}  // namespace dtf
