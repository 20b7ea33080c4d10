#include "core/samples/partial_view.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "core/geometry/surface_sampling.h"

namespace dtf {

Eigen::Vector3f randomViewDirection(uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> az(0.f, 2 * static_cast<float>(M_PI));
  std::uniform_real_distribution<float> el(10.f * static_cast<float>(M_PI) / 180, 80.f * static_cast<float>(M_PI) / 180);
  float a = az(rng), e = el(rng);
  // The camera sits at elevation e above the xz plane (y up) and looks towards the origin.
  Eigen::Vector3f camera(std::cos(e) * std::cos(a), std::sin(e), std::cos(e) * std::sin(a));
  return -camera;
}

PartialView partialView(const TriangleMesh& mesh, const Eigen::Vector3f& viewDirection, int count, float noiseStd,
                        uint32_t seed) {
  PartialView view;
  view.viewDirection = viewDirection.normalized();
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Vector3f> pts = sampleSurfaceUniform(mesh, std::max(20 * count, 20000), seed, &normals);
  // Orthographic z-buffer: image axes u, w perpendicular to the view direction.
  Eigen::Vector3f d = view.viewDirection;
  Eigen::Vector3f u = d.unitOrthogonal(), w = d.cross(u);
  const int n = 128;
  const float half = 0.6f, cell = 2 * half / n, tolerance = 0.01f;
  std::vector<float> depth(n * n, std::numeric_limits<float>::infinity());
  auto pixel = [&](const Eigen::Vector3f& p) {
    int i = std::clamp(static_cast<int>((p.dot(u) + half) / cell), 0, n - 1);
    int j = std::clamp(static_cast<int>((p.dot(w) + half) / cell), 0, n - 1);
    return j * n + i;
  };
  for (const auto& p : pts) depth[pixel(p)] = std::min(depth[pixel(p)], p.dot(d));
  std::vector<Eigen::Vector3f> visible;
  for (size_t k = 0; k < pts.size(); ++k)
    if (pts[k].dot(d) <= depth[pixel(pts[k])] + tolerance && normals[k].dot(d) < 0) visible.push_back(pts[k]);
  std::mt19937 rng(seed + 1);
  std::shuffle(visible.begin(), visible.end(), rng);
  if (static_cast<int>(visible.size()) > count) visible.resize(count);
  std::normal_distribution<float> noise(0.f, noiseStd);
  for (auto& p : visible) p += Eigen::Vector3f(noise(rng), noise(rng), noise(rng));
  view.points = std::move(visible);
  return view;
}

}  // namespace dtf
