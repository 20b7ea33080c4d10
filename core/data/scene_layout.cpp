#include "core/data/scene_layout.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "core/geometry/object_pose.h"

namespace dtf {

void measureSceneModel(SceneModel& model) {
  double r = 0.0, lo = 1e30;
  for (const auto& v : model.mesh.vertices) {
    r = std::max(r, std::hypot(double(v.x()), double(v.z())));
    lo = std::min(lo, double(v.y()));
  }
  model.footprintRadius = r;
  model.bottomY = model.mesh.vertices.empty() ? 0.0 : lo;
}

const SceneModel& sceneModel(const SceneCatalog& catalog, const SceneObject& object) {
  return object.distractor ? catalog.distractors.at(object.modelIndex) : catalog.instances.at(object.modelIndex);
}

Eigen::Matrix3d objectToWorldRotation(const SceneObject& object) { return rotationAboutY(object.yawRad); }

double layoutRadiusM(const SceneCatalog& catalog, const SceneLayout& layout) {
  double r = 0.0;
  for (const auto& o : layout.objects) {
    const SceneModel& m = sceneModel(catalog, o);
    r = std::max(r, std::hypot(o.positionM.x(), o.positionM.z()) + m.footprintRadius * m.scaleM);
  }
  return r;
}

SceneLayout sampleSceneLayout(const SceneCatalog& catalog, const SceneLayoutOptions& options, Rng& rng, Rng* scanRng) {
  SceneLayout layout;
  const int numObjects = options.minObjects + static_cast<int>(rng.below(std::max(1, options.maxObjects - options.minObjects + 1)));
  const int numDistractors =
      catalog.distractors.empty()
          ? 0
          : options.minDistractors + static_cast<int>(rng.below(std::max(1, options.maxDistractors - options.minDistractors + 1)));
  if (numObjects > 0 && catalog.instances.empty()) throw InputError("scene catalog", "no instances to place");

  // Which models: a uniformly random category, then one of its instances, so categories are
  // balanced whatever the number of instances per category.
  // Scanned instances are kept apart: the procedural draw happens as without them, and the scan
  // stream then decides whether a scan of the same category replaces it.
  std::vector<std::vector<int>> byCategory(kNumCategories), scansByCategory(kNumCategories);
  for (int i = 0; i < static_cast<int>(catalog.instances.size()); ++i) {
    const int c = categoryIndex(catalog.instances[i].category);
    if (c >= 0) (catalog.instances[i].scanned ? scansByCategory : byCategory)[c].push_back(i);
  }
  std::vector<int> available;
  for (int c = 0; c < kNumCategories; ++c)
    if (!byCategory[c].empty()) available.push_back(c);
  std::vector<SceneObject> candidates;
  for (int k = 0; k < numObjects && !available.empty(); ++k) {
    SceneObject o;
    const int category = available[static_cast<int>(rng.below(static_cast<int>(available.size())))];
    const auto& pool = byCategory[category];
    o.modelIndex = pool[static_cast<int>(rng.below(static_cast<int>(pool.size())))];
    const auto& scans = scansByCategory[category];
    if (scanRng && options.scanShare > 0 && !scans.empty() && scanRng->uniform() < options.scanShare)
      o.modelIndex = scans[static_cast<int>(scanRng->below(static_cast<int>(scans.size())))];
    candidates.push_back(o);
  }
  for (int k = 0; k < numDistractors; ++k) {
    SceneObject o;
    o.distractor = true;
    o.modelIndex = static_cast<int>(rng.below(static_cast<int>(catalog.distractors.size())));
    candidates.push_back(o);
  }

  // Rejection sampling of positions: footprint circles must be disjoint (with a gap). Upright
  // objects on a plane whose footprints are disjoint cannot intersect. The largest go first and
  // the disc is sized by the footprints' total area, so that big objects (laptops) are not the
  // ones dropped; the disc widens slowly while a spot is not found.
  std::vector<double> radii;
  double area = 0.0;
  for (const auto& o : candidates) {
    const SceneModel& m = sceneModel(catalog, o);
    radii.push_back(m.footprintRadius * m.scaleM);
    area += std::pow(radii.back() + options.gapM, 2);
  }
  std::vector<int> order(candidates.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return radii[a] > radii[b]; });
  const double baseRadius = std::max(options.minPlacementRadiusM, std::sqrt(area / options.packingDensity));
  struct Placed {
    Eigen::Vector2d xz;
    double radius;
  };
  std::vector<Placed> placed;
  for (int index : order) {
    SceneObject& o = candidates[index];
    const SceneModel& m = sceneModel(catalog, o);
    const double radius = radii[index];
    bool ok = false;
    Eigen::Vector2d xz;
    double placementRadius = baseRadius;
    for (int attempt = 0; attempt < 300 && !ok; ++attempt) {
      if (attempt >= 100) placementRadius *= 1.01;
      const double rho = placementRadius * std::sqrt(rng.uniform()), phi = 2.0 * M_PI * rng.uniform();
      xz = {rho * std::cos(phi), rho * std::sin(phi)};
      ok = std::all_of(placed.begin(), placed.end(),
                       [&](const Placed& p) { return (p.xz - xz).norm() >= p.radius + radius + options.gapM; });
    }
    o.yawRad = 2.0 * M_PI * rng.uniform();
    o.appearance = sampleObjectAppearance(m.category, rng);
    if (!ok) continue;
    placed.push_back({xz, radius});
    o.positionM = {xz.x(), -m.bottomY * m.scaleM, xz.y()};
    o.instanceId = static_cast<int>(layout.objects.size()) + 1;
    layout.objects.push_back(o);
  }

  // Table: wood-like grain in warm browns, or a plain painted / cloth top in any colour.
  TableAppearance& t = layout.table;
  if (rng.uniform() < 0.6) {
    const float h = static_cast<float>(rng.uniform(0.05, 0.11)), v = static_cast<float>(rng.uniform(0.35, 0.8));
    t.colorA = hsvToRgb(h, static_cast<float>(rng.uniform(0.35, 0.65)), v);
    t.colorB = hsvToRgb(h, static_cast<float>(rng.uniform(0.45, 0.75)), 0.82f * v);
  } else {
    const float h = static_cast<float>(rng.uniform()), s = static_cast<float>(rng.uniform(0.0, 0.4)),
                v = static_cast<float>(rng.uniform(0.3, 0.9));
    t.colorA = hsvToRgb(h, s, v);
    t.colorB = hsvToRgb(h, s, 0.9f * v);
  }
  t.grainFrequency = static_cast<float>(rng.uniform(7.0, 16.0));
  t.grainAngle = static_cast<float>(rng.uniform(0.0, M_PI));
  t.floorColor = hsvToRgb(static_cast<float>(rng.uniform()), static_cast<float>(rng.uniform(0.0, 0.3)),
                          static_cast<float>(rng.uniform(0.2, 0.5)));
  t.seed = rng.nextU64();

  // One directional light from above (elevation 35-85 degrees, any azimuth) plus ambient.
  const double elev = rng.uniform(35.0, 85.0) * M_PI / 180.0, azim = rng.uniform(0.0, 2.0 * M_PI);
  layout.light.towardsLight = {std::cos(elev) * std::cos(azim), std::sin(elev), std::cos(elev) * std::sin(azim)};
  layout.light.ambient = rng.uniform(0.25, 0.45);
  layout.light.diffuse = rng.uniform(0.55, 0.85);
  return layout;
}

}  // namespace dtf
