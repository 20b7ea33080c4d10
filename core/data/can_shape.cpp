// Can: a closed solid of revolution with a domed bottom on a standing ring, tapered base and top,
// a rolled rim bead and a lid recessed below it; food tins (wide families) press ribs into the
// side wall. y up, bottom at y = 0.
#include <cmath>
#include <memory>

#include "core/data/metric_shape.h"
#include "core/data/profile_curves.h"
#include "core/data/revolved_profile.h"
#include "core/data/shape_families.h"

namespace dtf {

MetricShape buildCan(const ShapeParams& params) {
  const float R = static_cast<float>(shapeParam(params, "radius"));
  const float H = 2 * R * static_cast<float>(shapeParam(params, "aspect"));
  // The top taper loses at most 1.2x its height in radius (no flat ledges), and is never empty.
  const float neckH = std::max(0.002f, H * static_cast<float>(shapeParam(params, "neck_fraction")));
  const float rNeck = R - std::min(R * static_cast<float>(shapeParam(params, "neck_inset")), 1.2f * neckH);
  const float rBase = R * (1 - static_cast<float>(shapeParam(params, "base_inset")));
  const float baseH = H * static_cast<float>(shapeParam(params, "base_taper_fraction"));
  const float bead = static_cast<float>(shapeParam(params, "rim_bead"));
  const float recess = std::max(static_cast<float>(shapeParam(params, "lid_recess")), bead + 0.001f);
  const float dome = std::min(static_cast<float>(shapeParam(params, "bottom_dome")), 0.25f * H);

  // The standing ring sits a little inside the base radius; inside it the bottom domes upwards.
  const float rRing = rBase - std::min(0.003f, 0.3f * rBase);
  std::vector<Eigen::Vector2f> pts;
  const int domeSteps = 16;
  for (int i = 0; i < domeSteps; ++i) {
    float u = static_cast<float>(i) / domeSteps;
    pts.emplace_back(u * rRing, dome * (1 - u * u));
  }
  const float yRimTop = H;
  const float yBead = yRimTop - bead;  // bead centre height
  const float rBeadOuter = rNeck;      // the bead's outer edge continues the neck
  std::vector<Eigen::Vector2f> wall = filletPolyline(
      {pts.back(), {rRing, 0}, {rBase, 0}, {R, baseH}, {R, H - neckH - bead}, {rBeadOuter, yBead}},
      {0, 0.4f * std::min(rBase - rRing, 0.003f) + 0.0005f, std::min(0.004f, 0.5f * baseH), std::min(0.006f, 0.4f * baseH + 0.002f),
       std::min(0.01f, 0.5f * neckH + 0.001f), 0},
      0.15f);
  pts.pop_back();
  wall.pop_back();
  // Ribs: n grooves of depth ribDepth, sin^2-shaped, spread over the straight part of the wall
  // (clear of the base and neck fillets).
  const int ribs = static_cast<int>(shapeParamOr(params, "rib_count", 0.0));
  const float yRibLow = baseH + std::min(0.006f, 0.4f * baseH + 0.002f) + 0.002f;
  const float yRibHigh = H - neckH - bead - std::min(0.01f, 0.5f * neckH + 0.001f) - 0.002f;
  if (ribs >= 1 && yRibHigh - yRibLow > 0.004f * ribs) {
    const float ribDepth = static_cast<float>(shapeParam(params, "rib_depth"));
    wall = subdividePolyline(wall, std::min(0.001f, 0.1f * (yRibHigh - yRibLow) / ribs));
    for (auto& p : wall) {
      if (p.y() <= yRibLow || p.y() >= yRibHigh || p.x() < R - 1e-6f) continue;
      const float s = std::sin(static_cast<float>(M_PI) * ribs * (p.y() - yRibLow) / (yRibHigh - yRibLow));
      p.x() -= ribDepth * s * s;
    }
  }
  pts.insert(pts.end(), wall.begin(), wall.end());
  // Rim bead: a half circle over the top, then down the inside of the rim to the lid.
  appendArc(pts, {rBeadOuter - bead, yBead}, bead, 0.0f, static_cast<float>(M_PI), 0.3f);
  const float rLid = rBeadOuter - 2 * bead;
  std::vector<Eigen::Vector2f> lid = filletPolyline(
      {pts.back(), {rLid, H - recess}, {0, H - recess}}, {0, std::min(0.0015f, 0.4f * recess), 0}, 0.2f);
  pts.insert(pts.end(), lid.begin() + 1, lid.end());

  auto profile = std::make_shared<RevolvedProfile>(pts);
  MetricShape shape;
  shape.bounds = profile->bounds();
  shape.partNames = {"can"};
  shape.eval = [profile](const Eigen::Vector3f& p, int* part) {
    if (part) *part = 0;
    return (*profile)(p);
  };
  return shape;
}

}  // namespace dtf
