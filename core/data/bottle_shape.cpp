// Bottle: a solid of revolution (body, shoulder, neck) with a screw cap. The wide families add an
// oval body (squeezed along z, as shampoo and detergent bottles are, turning round again over the
// shoulder so that neck and cap stay round) and, for a jug, a handle on the +x side from the body
// up to the shoulder: a tube along a superellipse half in the xy plane whose ends sit inside the
// solid. y up, base at y = 0.
#include <algorithm>
#include <cmath>
#include <memory>

#include "core/data/metric_shape.h"
#include "core/data/profile_curves.h"
#include "core/data/revolved_profile.h"
#include "core/data/sdf_primitives.h"
#include "core/data/shape_families.h"

namespace dtf {

namespace {

// Radius of the solid at height y (on the rising outer side of the profile: body and shoulder).
float profileRadiusAt(const std::vector<Eigen::Vector2f>& pts, float y) {
  for (size_t i = 1; i < pts.size(); ++i) {
    const Eigen::Vector2f &a = pts[i - 1], &b = pts[i];
    if (b.y() > a.y() && a.y() <= y && y <= b.y()) return a.x() + (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y());
  }
  return 0;
}

// The revolved solid squeezed along z by k(y): `oval` up to the shoulder, 1 from the neck up, and
// over the shoulder falling with the radius, from oval at the body's radius to 1 at the neck's, so
// that the squeezed shoulder narrows steadily along z too. oval * distance at (x, y, z / k(y))
// keeps the zero set exact and bounds the distance from below (the squeeze only shortens lengths,
// by at most oval).
struct OvalBody {
  std::shared_ptr<RevolvedProfile> profile;
  float oval, yBody, yNeck;
  std::vector<Eigen::Vector2f> shoulder;  // (r, y) rising from the body's top to the neck
  float k(float y) const {
    if (y <= yBody) return oval;
    if (y >= yNeck) return 1;
    const float r0 = shoulder.front().x(), rNeck = shoulder.back().x();
    float r = rNeck;
    for (size_t i = 1; i < shoulder.size(); ++i)
      if (y <= shoulder[i].y()) {
        const Eigen::Vector2f &a = shoulder[i - 1], &b = shoulder[i];
        r = b.y() > a.y() ? a.x() + (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) : b.x();
        break;
      }
    return 1 - (1 - oval) * std::clamp((r - rNeck) / std::max(r0 - rNeck, 1e-6f), 0.0f, 1.0f);
  }
  float operator()(const Eigen::Vector3f& p) const {
    if (oval >= 1) return (*profile)(p);
    return oval * (*profile)(Eigen::Vector3f(p.x(), p.y(), p.z() / k(p.y())));
  }
  // Half extent along z: the largest r(y) k(y) along the profile (segments sampled finely).
  float halfDepth() const {
    const auto& pts = profile->points();
    float z = 0;
    for (size_t i = 1; i < pts.size(); ++i)
      for (int j = 0; j <= 8; ++j) {
        const Eigen::Vector2f q = pts[i - 1] + (pts[i] - pts[i - 1]) * (j / 8.0f);
        z = std::max(z, q.x() * k(q.y()));
      }
    return z;
  }
};

// The wide parts: the oval body and the jug handle (reach 0: none).
MetricShape withWideParts(const ShapeParams& params, const std::shared_ptr<RevolvedProfile>& profile, float yBody,
                          float shoulderH, float yCap, float reach, float oval) {
  OvalBody body{profile, oval, yBody, yBody + shoulderH, {}};
  body.shoulder.emplace_back(profileRadiusAt(profile->points(), yBody), yBody);
  for (const auto& q : profile->points())
    if (q.y() > yBody && q.y() < body.yNeck && q.x() > 0) body.shoulder.push_back(q);
  body.shoulder.emplace_back(profileRadiusAt(profile->points(), body.yNeck), body.yNeck);
  MetricShape shape;
  shape.bounds = profile->bounds();
  if (oval < 1) {
    const float z = body.halfDepth();
    shape.bounds.min().z() = -z;
    shape.bounds.max().z() = z;
  }
  if (reach <= 0) {
    shape.partNames = {"body", "cap"};
    shape.eval = [body, yCap](const Eigen::Vector3f& p, int* part) {
      if (part) *part = p.y() > yCap ? 1 : 0;
      return body(p);
    };
    return shape;
  }
  const float handleR = static_cast<float>(shapeParam(params, "handle_radius"));
  const float yLow = yBody * static_cast<float>(shapeParam(params, "handle_bottom"));
  const float yHigh = yBody + shoulderH * static_cast<float>(shapeParam(params, "handle_top"));
  // The centre line starts 1.5 tube radii inside the surface at both joints, so the tube's ends are
  // buried in the solid (the union leaves no internal faces), and bulges out by `reach`.
  const float yc = 0.5f * (yHigh + yLow), b = 0.5f * (yHigh - yLow);
  std::vector<Eigen::Vector2f> curve;
  const int steps = 48;
  float xMax = 0;
  for (int i = 0; i <= steps; ++i) {
    const float t = static_cast<float>(M_PI) * static_cast<float>(i) / steps;
    const float y = yc + b * signedPow(std::cos(t), 2.0f / 2.5f);
    const float x = profileRadiusAt(profile->points(), y) - 1.5f * handleR + reach * signedPow(std::sin(t), 2.0f / 2.5f);
    curve.emplace_back(x, y);
    xMax = std::max(xMax, x);
  }
  shape.bounds.extend(Eigen::Vector3f(xMax + handleR, yc, 0));
  shape.partNames = {"body", "cap", "handle"};
  shape.eval = [body, curve, handleR, yCap](const Eigen::Vector3f& p, int* part) {
    const float dBody = body(p);
    const float dHandle = sdf::ribbonTube(curve, p, 0.0f, handleR);
    if (part) *part = dHandle < dBody ? 2 : p.y() > yCap ? 1 : 0;
    return std::min(dBody, dHandle);
  };
  return shape;
}

}  // namespace

MetricShape buildBottle(const ShapeParams& params) {
  const float H = static_cast<float>(shapeParam(params, "height"));
  const float R = H * static_cast<float>(shapeParam(params, "radius_ratio"));
  const float shoulderH = H * static_cast<float>(shapeParam(params, "shoulder_fraction"));
  const float neckH = H * static_cast<float>(shapeParam(params, "neck_fraction"));
  const float capH = H * static_cast<float>(shapeParam(params, "cap_fraction"));
  const float roundness = static_cast<float>(shapeParam(params, "shoulder_roundness"));
  const float rNeck = std::max(0.009f, R * static_cast<float>(shapeParam(params, "neck_ratio")));
  const float rCap = rNeck * static_cast<float>(shapeParam(params, "cap_flare"));
  const float bulge = static_cast<float>(shapeParam(params, "bulge"));
  const float bulgePos = static_cast<float>(shapeParam(params, "bulge_position"));
  const float rBottom = R * static_cast<float>(shapeParam(params, "bottom_rounding"));

  const float yBody = H - capH - neckH - shoulderH;  // where the shoulder starts
  const float yNeck = yBody + shoulderH;
  const float yCap = H - capH;

  // Body: a straight wall with a rounded bottom edge, then displaced radially by the bulge, whose
  // profile sin(pi u^g) peaks at u = bulgePos and vanishes at the bottom and at the shoulder.
  std::vector<Eigen::Vector2f> body =
      filletPolyline({{0, 0}, {R, 0}, {R, yBody}, {0.5f * R, yBody}}, {0, rBottom, 0, 0}, 0.12f);
  body.pop_back();
  body = subdividePolyline(body, H / 60);
  const float g = std::log(0.5f) / std::log(bulgePos);
  for (auto& p : body) {
    float u = std::clamp(p.y() / yBody, 0.0f, 1.0f);
    p.x() *= 1.0f + bulge * std::sin(static_cast<float>(M_PI) * std::pow(u, g));
  }
  std::vector<Eigen::Vector2f> pts = body;
  // Shoulder: a superellipse quarter from (R, yBody) to (rNeck, yNeck).
  const int shoulderSteps = 28;
  for (int i = 1; i <= shoulderSteps; ++i) {
    float phi = 0.5f * static_cast<float>(M_PI) * static_cast<float>(i) / shoulderSteps;
    float c = std::pow(std::max(0.0f, std::cos(phi)), 2.0f / roundness);
    float s = std::pow(std::max(0.0f, std::sin(phi)), 2.0f / roundness);
    pts.emplace_back(rNeck + (R - rNeck) * c, yBody + shoulderH * s);
  }
  // Neck and cap, with the cap's edges rounded.
  std::vector<Eigen::Vector2f> top = filletPolyline(
      {{rNeck, yNeck}, {rNeck, yCap}, {rCap, yCap}, {rCap, H}, {0, H}},
      {0, 0, std::min(0.0015f, 0.3f * (rCap - rNeck)), 0.25f * rCap, 0}, 0.15f);
  pts.insert(pts.end(), top.begin() + 1, top.end());

  auto profile = std::make_shared<RevolvedProfile>(pts);
  MetricShape shape;
  shape.bounds = profile->bounds();
  const float handleReach = static_cast<float>(shapeParamOr(params, "handle_reach", 0.0));
  const float oval = static_cast<float>(shapeParamOr(params, "oval_ratio", 1.0));
  if (handleReach > 0 || oval < 1) return withWideParts(params, profile, yBody, shoulderH, yCap, handleReach, oval);
  shape.partNames = {"body", "cap"};
  shape.eval = [profile, yCap](const Eigen::Vector3f& p, int* part) {
    if (part) *part = p.y() > yCap ? 1 : 0;
    return (*profile)(p);
  };
  return shape;
}

}  // namespace dtf
