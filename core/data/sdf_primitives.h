// Exact signed distances of the primitives the category shapes are built from (negative inside).
// Hard unions (min) and subtractions (max(a, -b)) of exact distances stay Lipschitz-1 and exact
// at and near the surface away from creases, which is what the samples and the tests need; smooth
// blends are avoided because they bend the distance away from the true one.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

namespace dtf::sdf {

// Box with half extents `half` centred at the origin, edges rounded by `radius` (<= min half).
inline float roundBox(const Eigen::Vector3f& p, const Eigen::Vector3f& half, float radius) {
  Eigen::Vector3f q = p.cwiseAbs() - (half - Eigen::Vector3f::Constant(radius));
  return q.cwiseMax(0.0f).norm() + std::min(q.maxCoeff(), 0.0f) - radius;
}

// A slab: the rectangle |x| <= halfX, |z| <= halfZ with corners rounded by planRadius, extruded
// over |y| <= halfY, all edges then rounded by edgeRadius (<= halfY, <= planRadius).
inline float roundedSlab(const Eigen::Vector3f& p, float halfX, float halfY, float halfZ, float planRadius,
                         float edgeRadius) {
  // Exact 2D rounded rectangle, shrunk by edgeRadius, then extruded and re-inflated.
  float qx = std::abs(p.x()) - (halfX - planRadius), qz = std::abs(p.z()) - (halfZ - planRadius);
  float d2 = std::sqrt(std::max(qx, 0.0f) * std::max(qx, 0.0f) + std::max(qz, 0.0f) * std::max(qz, 0.0f)) +
             std::min(std::max(qx, qz), 0.0f) - planRadius + edgeRadius;
  float dy = std::abs(p.y()) - (halfY - edgeRadius);
  return std::min(std::max(d2, dy), 0.0f) +
         std::sqrt(std::max(d2, 0.0f) * std::max(d2, 0.0f) + std::max(dy, 0.0f) * std::max(dy, 0.0f)) - edgeRadius;
}

// Cylinder about the z axis, radius r, from z = z0 to z = z1, edges rounded by `radius`.
inline float cylinderZ(const Eigen::Vector3f& p, float r, float z0, float z1, float radius = 0.0f) {
  float halfLen = 0.5f * (z1 - z0), zc = 0.5f * (z0 + z1);
  float dx = std::sqrt(p.x() * p.x() + p.y() * p.y()) - (r - radius);
  float dz = std::abs(p.z() - zc) - (halfLen - radius);
  return std::min(std::max(dx, dz), 0.0f) + std::sqrt(std::max(dx, 0.0f) * std::max(dx, 0.0f) +
                                                      std::max(dz, 0.0f) * std::max(dz, 0.0f)) - radius;
}

// Same about the y axis, from y = y0 to y = y1.
inline float cylinderY(const Eigen::Vector3f& p, float r, float y0, float y1, float radius = 0.0f) {
  return cylinderZ(Eigen::Vector3f(p.x(), p.z(), p.y()), r, y0, y1, radius);
}

// Unsigned distance from a 2D point to a polyline.
inline float polylineDistance2d(const std::vector<Eigen::Vector2f>& pts, const Eigen::Vector2f& q) {
  float best = std::numeric_limits<float>::max();
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    Eigen::Vector2f e = pts[i + 1] - pts[i], w = q - pts[i];
    float l2 = e.squaredNorm();
    float t = l2 > 0 ? std::clamp(w.dot(e) / l2, 0.0f, 1.0f) : 0.0f;
    best = std::min(best, (w - e * t).squaredNorm());
  }
  return std::sqrt(best);
}

// A flat ribbon (a polyline in the z = 0 plane swept over z in [-halfWidth, halfWidth]) thickened
// by `radius`: a tube with a stadium cross-section. Exact, since the distance to the ribbon is
// sqrt(d2^2 + max(|z| - halfWidth, 0)^2) with d2 the in-plane distance to the polyline.
inline float ribbonTube(const std::vector<Eigen::Vector2f>& curve, const Eigen::Vector3f& p, float halfWidth,
                        float radius) {
  float d2 = polylineDistance2d(curve, Eigen::Vector2f(p.x(), p.y()));
  float dz = std::max(std::abs(p.z()) - halfWidth, 0.0f);
  return std::sqrt(d2 * d2 + dz * dz) - radius;
}

// Bounding box of a box with half extents `half`, rotated by R and centred at c.
inline Eigen::AlignedBox3f rotatedBoxBounds(const Eigen::Matrix3f& R, const Eigen::Vector3f& c,
                                            const Eigen::Vector3f& half) {
  Eigen::Vector3f ext = R.cwiseAbs() * half;
  return Eigen::AlignedBox3f(c - ext, c + ext);
}

}  // namespace dtf::sdf
