// The template grid (core/field/template_grid.h) against analytic fields: near the surface it
// matches the field to interpolation accuracy, far away it keeps the sign, outside the cube it
// clamps, and it costs far fewer evaluations than the full grid.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/field/template_grid.h"

namespace dtf::field {
namespace {

BatchedField countingSphere(float radius, size_t& evaluations) {
  return [radius, &evaluations](const std::vector<Eigen::Vector3f>& pts, std::vector<float>& sdf) {
    sdf.resize(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) sdf[i] = pts[i].norm() - radius;
    evaluations += pts.size();
  };
}

TEST(TemplateGrid, MatchesTheFieldNearTheSurfaceAndKeepsTheSignFarAway) {
  size_t calls = 0;
  const TemplateGrid grid(countingSphere(0.3f, calls), {1.f, 2.f}, {64, 0.7f, 1.5f});
  EXPECT_EQ(grid.networkEvaluations(), calls);
  EXPECT_LT(calls * 2, size_t(65) * 65 * 65);  // only the band near the surface is evaluated
  EXPECT_EQ(grid.templateCode(), (std::vector<float>{1.f, 2.f}));
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-0.7f, 0.7f);
  const float cell = 1.4f / 64;
  double worstNear = 0;
  for (int n = 0; n < 20000; ++n) {
    const Eigen::Vector3f q(u(rng), u(rng), u(rng));
    const float truth = q.norm() - 0.3f, value = grid.at(q);
    if (std::abs(truth) < 2 * cell) worstNear = std::max(worstNear, double(std::abs(value - truth)));
    else EXPECT_EQ(value > 0, truth > 0) << q.transpose();
  }
  // Trilinear interpolation of |q| - r over a cell: error about cell^2 / (8 r) (~6e-4 here).
  EXPECT_LT(worstNear, cell * cell / 0.3f);
}

TEST(TemplateGrid, FeatureMajorLookupEqualsPointLookupAndOutsideClamps) {
  size_t calls = 0;
  const TemplateGrid grid(countingSphere(0.25f, calls), {}, {32, 0.5f, 1.5f});
  const std::vector<Eigen::Vector3f> pts = {{0.f, 0.f, 0.f}, {0.25f, 0.f, 0.f}, {0.1f, -0.2f, 0.05f}, {3.f, -9.f, 0.f}};
  std::vector<float> rows(3 * pts.size()), out(pts.size());
  for (size_t i = 0; i < pts.size(); ++i)
    for (int a = 0; a < 3; ++a) rows[a * pts.size() + i] = pts[i][a];
  grid.lookup(rows.data(), pts.size(), pts.size(), out.data());
  for (size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(out[i], grid.at(pts[i]));
  EXPECT_NEAR(out[0], -0.25f, 1e-5f);  // a grid point: the field's own value
  EXPECT_NEAR(out[1], 0.f, 2e-3f);
  // Far outside: the value at the cube's nearest corner (0.5, -0.5, 0), outside the sphere.
  EXPECT_NEAR(out[3], std::sqrt(0.5f) - 0.25f, 0.05f);
}

TEST(TemplateGrid, ABadResolutionIsRefused) {
  size_t calls = 0;
  EXPECT_THROW(TemplateGrid(countingSphere(0.3f, calls), {}, {40, 0.7f, 1.5f}), std::invalid_argument);
  EXPECT_THROW(TemplateGrid(countingSphere(0.3f, calls), {}, {64, 0.f, 1.5f}), std::invalid_argument);
}

}  // namespace
}  // namespace dtf::field
