// Mug: a hollow solid of revolution (tapered or barrel-shaped wall, rounded rim, thick bottom) with
// a handle on the +x side: a tube along a superellipse arc in the xy plane. The part of the handle
// inside the body's outer envelope is cut away, so the handle neither pokes into the cup nor
// leaves internal faces. y up, bottom at y = 0, handle towards +x, symmetric under z -> -z.
#include <cmath>
#include <memory>

#include "core/data/metric_shape.h"
#include "core/data/profile_curves.h"
#include "core/data/revolved_profile.h"
#include "core/data/sdf_primitives.h"

namespace dtf {

namespace {
struct MugSdf {
  RevolvedProfile body;      // the hollow cup
  RevolvedProfile envelope;  // the cup filled up to the rim
  std::vector<Eigen::Vector2f> handleCurve;
  float handleHalfWidth, handleRadius;
  Eigen::Vector3f handleBoxCentre, handleBoxHalf;  // box around the handle tube

  float operator()(const Eigen::Vector3f& p, int* part) const {
    float dBody = body(p);
    // The distance to the handle's box bounds the distance to the handle from below.
    Eigen::Vector3f q = ((p - handleBoxCentre).cwiseAbs() - handleBoxHalf).cwiseMax(0.0f);
    if (q.norm() >= dBody) {
      if (part) *part = 0;
      return dBody;
    }
    float dHandle = sdf::ribbonTube(handleCurve, p, handleHalfWidth, handleRadius);
    if (dHandle < dBody + 0.02f) dHandle = std::max(dHandle, -envelope(p));  // only matters near the handle
    if (part) *part = dHandle < dBody ? 1 : 0;
    return std::min(dBody, dHandle);
  }
};
}  // namespace

MetricShape buildMug(const ShapeParams& params) {
  const float R = static_cast<float>(shapeParam(params, "radius"));
  const float H = static_cast<float>(shapeParam(params, "height"));
  const float taper = static_cast<float>(shapeParam(params, "taper"));
  const float bulge = static_cast<float>(shapeParam(params, "bulge"));
  const float wall = static_cast<float>(shapeParam(params, "wall_thickness"));
  const float tBottom = static_cast<float>(shapeParam(params, "bottom_thickness"));
  const float rBottom = static_cast<float>(shapeParam(params, "bottom_rounding"));
  const float handleR = static_cast<float>(shapeParam(params, "handle_radius"));
  const float yTop = std::min(H * static_cast<float>(shapeParam(params, "handle_top")), H - handleR - 0.004f);
  const float yBottom = std::max(H * static_cast<float>(shapeParam(params, "handle_bottom")), handleR + 0.004f);
  const float reach = static_cast<float>(shapeParam(params, "handle_reach"));
  const float roundness = static_cast<float>(shapeParam(params, "handle_roundness"));
  const float skew = static_cast<float>(shapeParam(params, "handle_skew"));
  const float flat = static_cast<float>(shapeParam(params, "handle_flat"));

  // Outer radius at height y: linear taper plus a barrel bulge that vanishes at bottom and rim.
  const float rTop = R * (1 + taper);
  auto outerRadius = [&](float y) {
    float u = std::clamp(y / H, 0.0f, 1.0f);
    return R + (rTop - R) * u + bulge * R * std::sin(static_cast<float>(M_PI) * u);
  };
  // Profile corners on the undisplaced cylinder of radius R; the taper and bulge are applied after
  // filleting by moving every point radially by outerRadius(y) - R.
  // Near the axis the shift fades out (linearly in r) so that the flat inner bottom keeps its order.
  const float innerFillet = std::min(0.3f * (R - wall), 0.01f);
  const float fullShiftRadius = R - wall - innerFillet;
  auto shapeProfile = [&](std::vector<Eigen::Vector2f> pts) {
    pts = subdividePolyline(pts, H / 40);
    for (auto& p : pts) p.x() += (outerRadius(p.y()) - R) * std::min(1.0f, p.x() / fullShiftRadius);
    return pts;
  };
  std::vector<Eigen::Vector2f> outerWall =
      filletPolyline({{0, 0}, {R, 0}, {R, H - 0.5f * wall}, {R - wall, H - 0.5f * wall}}, {0, rBottom, 0, 0}, 0.15f);
  outerWall.pop_back();
  std::vector<Eigen::Vector2f> pts = shapeProfile(outerWall);
  appendArc(pts, {outerRadius(H - 0.5f * wall) - 0.5f * wall, H - 0.5f * wall}, 0.5f * wall, 0.0f,
            static_cast<float>(M_PI), 0.3f);
  std::vector<Eigen::Vector2f> innerWall = filletPolyline(
      {{R - wall, H - 0.5f * wall}, {R - wall, tBottom}, {0, tBottom}}, {0, innerFillet, 0}, 0.15f);
  std::vector<Eigen::Vector2f> innerShaped = shapeProfile(innerWall);
  pts.insert(pts.end(), innerShaped.begin() + 1, innerShaped.end());

  std::vector<Eigen::Vector2f> env = shapeProfile(outerWall);
  env.emplace_back(outerRadius(H), H);
  env.emplace_back(0, H);

  // Handle centre line: starts inside the wall (half a wall thickness in) at both joints and
  // bulges out by `reach` along a superellipse half; skew moves the farthest point up or down.
  std::vector<Eigen::Vector2f> curve;
  const float yc = 0.5f * (yTop + yBottom), b = 0.5f * (yTop - yBottom);
  const int steps = 48;
  float xMax = 0;
  for (int i = 0; i <= steps; ++i) {
    float t = static_cast<float>(M_PI) * static_cast<float>(i) / steps;
    float y = yc + b * signedPow(std::cos(t), 2.0f / roundness);
    float out = reach * signedPow(std::sin(t), 2.0f / roundness) * (1 + skew * std::cos(t));
    float x = outerRadius(y) - 0.5f * wall + out;
    curve.emplace_back(x, y);
    xMax = std::max(xMax, x);
  }

  Eigen::AlignedBox3f handleBox;
  for (const auto& c : curve) handleBox.extend(Eigen::Vector3f(c.x(), c.y(), 0));
  handleBox.min() -= Eigen::Vector3f(handleR, handleR, handleR + flat);
  handleBox.max() += Eigen::Vector3f(handleR, handleR, handleR + flat);
  auto mug = std::make_shared<MugSdf>(
      MugSdf{RevolvedProfile(pts), RevolvedProfile(env), curve, flat, handleR, handleBox.center(), 0.5f * handleBox.sizes()});
  MetricShape shape;
  shape.bounds = mug->body.bounds();
  shape.bounds.extend(Eigen::Vector3f(xMax + handleR, yc, 0));
  shape.partNames = {"body", "handle"};
  shape.eval = [mug](const Eigen::Vector3f& p, int* part) { return (*mug)(p, part); };
  return shape;
}

}  // namespace dtf
