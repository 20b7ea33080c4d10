// Bottle: a solid of revolution (body, shoulder, neck) with a screw cap. y up, base at y = 0.
#include <algorithm>
#include <cmath>
#include <memory>

#include "core/data/metric_shape.h"
#include "core/data/profile_curves.h"
#include "core/data/revolved_profile.h"

namespace dtf {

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
  shape.partNames = {"body", "cap"};
  shape.eval = [profile, yCap](const Eigen::Vector3f& p, int* part) {
    if (part) *part = p.y() > yCap ? 1 : 0;
    return (*profile)(p);
  };
  return shape;
}

}  // namespace dtf
