// Laptop: a keyboard base (a rounded slab in the xz plane) and a screen lid hinged along the x
// axis at the back edge of the base (-z), opened by `opening_angle` so that the screen faces +z.
// y up, base bottom at y = 0.
#include <cmath>
#include <memory>

#include "core/data/metric_shape.h"
#include "core/data/sdf_primitives.h"

namespace dtf {

namespace {
struct LaptopSdf {
  float halfW, baseHalfT, halfD, lidHalfT, lidHalfL, planRadius, baseEdge, lidEdge;
  Eigen::Matrix3f lidRotation;  // columns: lid x, lid thickness direction, lid length direction
  Eigen::Vector3f lidCentre;

  float operator()(const Eigen::Vector3f& p, int* part) const {
    float dBase = sdf::roundedSlab(p - Eigen::Vector3f(0, baseHalfT, 0), halfW, baseHalfT, halfD, planRadius, baseEdge);
    // In lid coordinates the lid is a slab with thickness along y and length along z.
    Eigen::Vector3f q = lidRotation.transpose() * (p - lidCentre);
    float dLid = sdf::roundedSlab(q, halfW, lidHalfT, lidHalfL, planRadius, lidEdge);
    if (part) *part = dLid < dBase ? 1 : 0;
    return std::min(dBase, dLid);
  }
};
}  // namespace

MetricShape buildLaptop(const ShapeParams& params) {
  const float W = static_cast<float>(shapeParam(params, "width"));
  const float D = W * static_cast<float>(shapeParam(params, "depth_ratio"));
  const float lidT = static_cast<float>(shapeParam(params, "lid_thickness"));
  // The base is at least 1.6 lids thick so that the lid's hinge corner stays inside it.
  const float baseT = std::max(static_cast<float>(shapeParam(params, "base_thickness")), 1.6f * lidT);
  const float lidL = D * static_cast<float>(shapeParam(params, "lid_depth_ratio"));
  const float angle = static_cast<float>(shapeParam(params, "opening_angle") * M_PI / 180.0);
  const float planR = static_cast<float>(shapeParam(params, "corner_radius"));

  LaptopSdf s;
  s.halfW = 0.5f * W;
  s.baseHalfT = 0.5f * baseT;
  s.halfD = 0.5f * D;
  s.lidHalfT = 0.5f * lidT;
  s.lidHalfL = 0.5f * lidL;
  s.baseEdge = std::min(0.004f, 0.4f * baseT);
  s.lidEdge = std::min(0.003f, 0.4f * lidT);
  s.planRadius = std::max(planR, std::max(s.baseEdge, s.lidEdge));
  // Lid frame: u along the lid away from the hinge, n its thickness direction (backwards when
  // upright); the screen is the face at -n, looking towards +z. At angle 0 the lid lies closed on
  // the base; at 90 degrees it stands upright.
  const Eigen::Vector3f u(0, std::sin(angle), std::cos(angle));
  const Eigen::Vector3f n(0, std::cos(angle), -std::sin(angle));
  s.lidRotation.col(0) = Eigen::Vector3f::UnitX();
  s.lidRotation.col(1) = n;
  s.lidRotation.col(2) = u;
  // The hinge line sits half a lid thickness below the base top, one lid thickness in from the
  // back, so the lid always overlaps the base in a volume (a line contact would not be manifold).
  const Eigen::Vector3f hinge(0, baseT - 0.5f * lidT, -0.5f * D + lidT);
  s.lidCentre = hinge + u * s.lidHalfL + n * s.lidHalfT;

  MetricShape shape;
  shape.bounds = Eigen::AlignedBox3f(Eigen::Vector3f(-s.halfW, 0, -s.halfD), Eigen::Vector3f(s.halfW, baseT, s.halfD));
  // The lid's cross-section is a rectangle with corners rounded by lidEdge: its rotated box is
  // the rotated inner rectangle's box grown by lidEdge.
  Eigen::Vector3f inner(s.halfW - s.lidEdge, s.lidHalfT - s.lidEdge, s.lidHalfL - s.lidEdge);
  Eigen::AlignedBox3f lidBox = sdf::rotatedBoxBounds(s.lidRotation, s.lidCentre, inner);
  lidBox.min().array() -= s.lidEdge;
  lidBox.max().array() += s.lidEdge;
  lidBox.min().x() = -s.halfW;
  lidBox.max().x() = s.halfW;
  shape.bounds.extend(lidBox);
  shape.partNames = {"base", "lid"};
  auto laptop = std::make_shared<LaptopSdf>(s);
  shape.eval = [laptop](const Eigen::Vector3f& p, int* part) { return (*laptop)(p, part); };
  return shape;
}

}  // namespace dtf
