#include "core/data/scene_clutter.h"

#include <algorithm>
#include <cmath>

namespace dtf {

void addSceneClutter(const SceneCatalog& catalog, const SceneClutterOptions& options, SceneLayout& layout, Rng& rng) {
  if (catalog.distractors.empty()) return;
  struct Footprint {
    Eigen::Vector2d xz;
    double radius;
  };
  std::vector<Footprint> placed;
  int nextId = 1;
  for (const auto& o : layout.objects) {
    const SceneModel& m = sceneModel(catalog, o);
    placed.push_back({{o.positionM.x(), o.positionM.z()}, m.footprintRadius * m.scaleM});
    nextId = std::max(nextId, o.instanceId + 1);
  }
  const double discRadius = std::max(options.minRadiusM, layoutRadiusM(catalog, layout) + options.marginM);
  const int count =
      options.minExtra + static_cast<int>(rng.below(std::max(1, options.maxExtra - options.minExtra + 1)));
  for (int k = 0; k < count && nextId < 255; ++k) {
    SceneObject o;
    o.distractor = true;
    o.modelIndex = static_cast<int>(rng.below(catalog.distractors.size()));
    const SceneModel& m = catalog.distractors[o.modelIndex];
    const double radius = m.footprintRadius * m.scaleM;
    bool ok = false;
    Eigen::Vector2d xz;
    for (int attempt = 0; attempt < 100 && !ok; ++attempt) {
      const double rho = discRadius * std::sqrt(rng.uniform()), phi = 2.0 * M_PI * rng.uniform();
      xz = {rho * std::cos(phi), rho * std::sin(phi)};
      ok = std::all_of(placed.begin(), placed.end(), [&](const Footprint& p) {
        return (p.xz - xz).norm() >= p.radius + radius + options.gapM;
      });
    }
    o.yawRad = 2.0 * M_PI * rng.uniform();
    o.appearance = sampleObjectAppearance(m.category, rng);
    if (!ok) continue;
    // Inside the table top: the footprint circle must not hang over its edge.
    if (std::max(std::abs(xz.x()), std::abs(xz.y())) + radius > layout.tableHalfSizeM) continue;
    placed.push_back({xz, radius});
    o.positionM = {xz.x(), -m.bottomY * m.scaleM, xz.y()};
    o.instanceId = nextId++;
    layout.objects.push_back(o);
  }
}

}  // namespace dtf
