#include "core/data/profile_curves.h"

#include <algorithm>
#include <cmath>

namespace dtf {

std::vector<Eigen::Vector2f> filletPolyline(const std::vector<Eigen::Vector2f>& corners,
                                            const std::vector<float>& radii, float maxAngle) {
  const size_t n = corners.size();
  std::vector<Eigen::Vector2f> out;
  if (n < 3) return corners;
  // Each segment's length is shared by the fillets at its two ends: at most half each.
  std::vector<float> segLen(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) segLen[i] = (corners[i + 1] - corners[i]).norm();
  out.push_back(corners[0]);
  for (size_t i = 1; i + 1 < n; ++i) {
    float r = i < radii.size() ? radii[i] : 0.0f;
    Eigen::Vector2f p = corners[i];
    Eigen::Vector2f d1 = (p - corners[i - 1]).normalized();
    Eigen::Vector2f d2 = (corners[i + 1] - p).normalized();
    float cosTurn = std::clamp(d1.dot(d2), -1.0f, 1.0f);
    float turn = std::acos(cosTurn);  // angle the direction turns by
    if (r <= 0 || turn < 1e-4f || turn > static_cast<float>(M_PI) - 1e-3f) {
      out.push_back(p);
      continue;
    }
    float tangentLen = r * std::tan(turn / 2);
    float maxLen = 0.5f * std::min(segLen[i - 1], segLen[i]);
    if (i == 1) maxLen = std::min(segLen[0] * 0.999f, 0.5f * segLen[1]);
    if (i + 2 == n) maxLen = std::min(0.5f * segLen[i - 1], segLen[i] * 0.999f);
    if (tangentLen > maxLen) {
      tangentLen = maxLen;
      r = tangentLen / std::tan(turn / 2);
    }
    Eigen::Vector2f t1 = p - d1 * tangentLen;
    // Centre lies on the inner side of the turn, at distance r from both tangent points.
    float cross = d1.x() * d2.y() - d1.y() * d2.x();
    Eigen::Vector2f normal1 = cross > 0 ? Eigen::Vector2f(-d1.y(), d1.x()) : Eigen::Vector2f(d1.y(), -d1.x());
    Eigen::Vector2f centre = t1 + normal1 * r;
    int steps = std::max(1, static_cast<int>(std::ceil(turn / maxAngle)));
    Eigen::Vector2f v1 = t1 - centre;
    float sign = cross > 0 ? 1.0f : -1.0f;
    for (int s = 0; s <= steps; ++s) {
      float a = sign * turn * static_cast<float>(s) / static_cast<float>(steps);
      float c = std::cos(a), sn = std::sin(a);
      out.push_back(centre + Eigen::Vector2f(c * v1.x() - sn * v1.y(), sn * v1.x() + c * v1.y()));
    }
  }
  out.push_back(corners[n - 1]);
  return out;
}

void appendArc(std::vector<Eigen::Vector2f>& out, const Eigen::Vector2f& centre, float radius, float a0, float a1,
               float maxAngle) {
  int steps = std::max(1, static_cast<int>(std::ceil(std::abs(a1 - a0) / maxAngle)));
  for (int s = 0; s <= steps; ++s) {
    float a = a0 + (a1 - a0) * static_cast<float>(s) / static_cast<float>(steps);
    out.push_back(centre + radius * Eigen::Vector2f(std::cos(a), std::sin(a)));
  }
}

std::vector<Eigen::Vector2f> subdividePolyline(const std::vector<Eigen::Vector2f>& pts, float maxLength) {
  std::vector<Eigen::Vector2f> out;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (i > 0) {
      float len = (pts[i] - pts[i - 1]).norm();
      int pieces = static_cast<int>(std::ceil(len / maxLength));
      for (int k = 1; k < pieces; ++k)
        out.push_back(pts[i - 1] + (pts[i] - pts[i - 1]) * (static_cast<float>(k) / static_cast<float>(pieces)));
    }
    out.push_back(pts[i]);
  }
  return out;
}

float signedPow(float x, float e) { return x < 0 ? -std::pow(-x, e) : std::pow(x, e); }

}  // namespace dtf
