// Bowl: a thin-walled solid of revolution whose outer and inner walls are superellipse quarters,
// joined by a rounded rim, standing on a flat foot. The wide families add a foot ring (the foot
// hollowed from below inside a ring) and a rim that flares outwards. y up, foot at y = 0, opening
// towards +y.
#include <algorithm>
#include <cmath>
#include <memory>

#include "core/data/metric_shape.h"
#include "core/data/profile_curves.h"
#include "core/data/revolved_profile.h"
#include "core/data/shape_families.h"

namespace dtf {

MetricShape buildBowl(const ShapeParams& params) {
  const float R = static_cast<float>(shapeParam(params, "rim_radius"));
  const float h = R * static_cast<float>(shapeParam(params, "depth_ratio"));
  const float t = static_cast<float>(shapeParam(params, "wall_thickness"));
  const float n = static_cast<float>(shapeParam(params, "profile_exponent"));
  const float rFoot = R * static_cast<float>(shapeParam(params, "foot_radius_fraction"));
  const float footH = h * static_cast<float>(shapeParam(params, "foot_height_fraction"));
  const float tBottom = std::min(1.2f * t, 0.25f * h);
  const float yInner = footH + tBottom;  // lowest point inside
  const float Ri = R - t;
  const float e = 2.0f / n;

  // Outer wall (r, y) = (R cos^e, footH + (h - footH)(1 - sin^e)), phi from the rim down.
  // (cos and sin are clamped at 0: cos(pi/2) is -4e-8 in float, and pow of a negative is NaN.)
  auto superellipse = [e](float phi, float radius, float yLow, float yRim) {
    float c = std::pow(std::max(0.0f, std::cos(phi)), e), s = std::pow(std::max(0.0f, std::sin(phi)), e);
    return Eigen::Vector2f(radius * c, yLow + (yRim - yLow) * (1 - s));
  };
  auto outer = [&](float phi) { return superellipse(phi, R, footH, h); };
  auto inner = [&](float phi) { return superellipse(phi, Ri, yInner, h); };
  const int steps = 48;
  const float halfPi = 0.5f * static_cast<float>(M_PI);
  // The outer wall from the foot up: only where it lies outside the foot radius.
  std::vector<Eigen::Vector2f> outerPts;
  for (int i = steps; i >= 0; --i) {
    Eigen::Vector2f q = outer(halfPi * static_cast<float>(i) / steps);
    if (q.x() > rFoot) outerPts.push_back(q);
  }
  // Where the outer wall passes r = rFoot: cos(phi)^e = rFoot / R.
  const float phiFoot = std::acos(std::pow(rFoot / R, 1.0f / e));
  const Eigen::Vector2f footTop = outer(phiFoot);
  const float ringW = static_cast<float>(shapeParamOr(params, "foot_ring_width", 0.0));
  const float yRecess = footH * static_cast<float>(shapeParamOr(params, "foot_recess", 0.0));
  std::vector<Eigen::Vector2f> pts;
  if (ringW > 0 && yRecess > 0.001f && rFoot - ringW > 0.01f) {
    // Foot ring: the bottom inside the ring is lifted to yRecess (below the inner bottom at yInner).
    const float rIn = rFoot - ringW, f = std::min(0.001f, 0.3f * std::min(yRecess, ringW));
    pts = filletPolyline({{0, yRecess}, {rIn, yRecess}, {rIn, 0}, {rFoot, 0}, footTop, outerPts.front()},
                         {0, f, f, std::min({0.002f, 0.4f * footTop.y(), 0.4f * ringW}), 0, 0});
  } else {
    pts = filletPolyline({{0, 0}, {rFoot, 0}, footTop, outerPts.front()}, {0, std::min(0.002f, 0.4f * footTop.y()), 0, 0});
  }
  pts.pop_back();
  pts.insert(pts.end(), outerPts.begin(), outerPts.end());
  // Rounded rim: half circle over the top from the outer to the inner wall.
  pts.pop_back();  // the rim point (R, h) itself is the arc's start
  appendArc(pts, {R - 0.5f * t, h}, 0.5f * t, 0.0f, static_cast<float>(M_PI), 0.3f);
  for (int i = 1; i <= steps; ++i) pts.push_back(inner(halfPi * static_cast<float>(i) / steps));

  // Flared rim: above yFlare every point moves outwards by flare * R * w^2, w rising from 0 at
  // yFlare to 1 at the rim; both walls move alike at a height, so the rim keeps its thickness
  // across and the bottom (below yFlare) is untouched.
  const float flare = static_cast<float>(shapeParamOr(params, "rim_flare", 0.0));
  if (flare > 0) {
    const float yFlare = std::max(yInner + t, h * (1 - static_cast<float>(shapeParam(params, "flare_fraction"))));
    for (auto& p : pts) {
      const float w = std::clamp((p.y() - yFlare) / (h - yFlare), 0.0f, 1.0f);
      if (p.x() > 0) p.x() += flare * R * w * w;
    }
  }

  auto profile = std::make_shared<RevolvedProfile>(pts);
  MetricShape shape;
  shape.bounds = profile->bounds();
  shape.partNames = {"bowl"};
  shape.eval = [profile](const Eigen::Vector3f& p, int* part) {
    if (part) *part = 0;
    return (*profile)(p);
  };
  return shape;
}

}  // namespace dtf
