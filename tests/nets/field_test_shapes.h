// Analytic shapes for the field tests (spheres and boxes of varying size, exact SDFs), so the
// tests need no generated data set.
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/samples/field_shapes.h"

namespace dtf::nets::test {

inline float sphereSdf(const Eigen::Vector3f& p, float r) { return p.norm() - r; }
inline float boxSdf(const Eigen::Vector3f& p, const Eigen::Vector3f& half) {
  Eigen::Vector3f q = p.cwiseAbs() - half;
  return q.cwiseMax(0.f).norm() + std::min(q.maxCoeff(), 0.f);
}

// Volume samples (half near the surface, half uniform in [-0.55, 0.55]^3) and surface points by
// projecting random points onto the zero set along the SDF gradient.
inline SdfSamples sampleAnalytic(const std::function<float(const Eigen::Vector3f&)>& sdf, int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-0.55f, 0.55f);
  std::normal_distribution<float> n(0.f, 1.f);
  SdfSamples s;
  auto grad = [&](const Eigen::Vector3f& p) {
    const float h = 1e-3f;
    Eigen::Vector3f g;
    for (int d = 0; d < 3; ++d) {
      Eigen::Vector3f e = Eigen::Vector3f::Zero();
      e[d] = h;
      g[d] = (sdf(p + e) - sdf(p - e)) / (2 * h);
    }
    return g.normalized();
  };
  while (static_cast<int>(s.surfacePoints.size()) < count) {
    Eigen::Vector3f p(u(rng), u(rng), u(rng));
    for (int it = 0; it < 8; ++it) p -= sdf(p) * grad(p);
    if (std::abs(sdf(p)) > 1e-4f) continue;
    s.surfacePoints.push_back(p);
    s.surfaceNormals.push_back(grad(p));
  }
  for (int i = 0; i < count; ++i) {
    Eigen::Vector3f p = i % 2 ? Eigen::Vector3f(u(rng), u(rng), u(rng))
                              : Eigen::Vector3f(s.surfacePoints[i] + 0.03f * Eigen::Vector3f(n(rng), n(rng), n(rng)));
    s.points.push_back(p);
    s.sdf.push_back(sdf(p));
  }
  return s;
}

// Two "bottles" (spheres r = 0.25, 0.4) and two "cans" (boxes), names in the data-set style.
inline std::vector<FieldShape> analyticShapes(int count = 2000) {
  std::vector<FieldShape> shapes;
  shapes.push_back({"bottle_0000", Category::Bottle, sampleAnalytic([](auto& p) { return sphereSdf(p, 0.25f); }, count, 1)});
  shapes.push_back({"bottle_0001", Category::Bottle, sampleAnalytic([](auto& p) { return sphereSdf(p, 0.4f); }, count, 2)});
  shapes.push_back({"can_0000", Category::Can,
                    sampleAnalytic([](auto& p) { return boxSdf(p, {0.2f, 0.35f, 0.2f}); }, count, 3)});
  shapes.push_back({"can_0001", Category::Can,
                    sampleAnalytic([](auto& p) { return boxSdf(p, {0.3f, 0.25f, 0.3f}); }, count, 4)});
  return shapes;
}

}  // namespace dtf::nets::test
