#include "core/data/revolved_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dtf {

RevolvedProfile::RevolvedProfile(std::vector<Eigen::Vector2f> points) : points_(std::move(points)) {
  if (points_.size() < 3) throw std::invalid_argument("RevolvedProfile: needs at least 3 points");
  for (const auto& p : points_)
    if (!p.allFinite() || p.x() < -1e-6f) throw std::invalid_argument("RevolvedProfile: point off the half-plane");
  points_.front().x() = 0.0f;
  points_.back().x() = 0.0f;
  rMax_ = 0;
  yMin_ = yMax_ = points_[0].y();
  for (size_t i = 0; i < points_.size(); ++i) {
    rMax_ = std::max(rMax_, points_[i].x());
    yMin_ = std::min(yMin_, points_[i].y());
    yMax_ = std::max(yMax_, points_[i].y());
    if (i + 1 < points_.size()) {
      Eigen::Vector2f e = points_[i + 1] - points_[i];
      edges_.push_back(e);
      float l2 = e.squaredNorm();
      invLengthSq_.push_back(l2 > 0 ? 1.0f / l2 : 0.0f);
    }
  }
}

float RevolvedProfile::distance2d(const Eigen::Vector2f& q) const {
  float best = std::numeric_limits<float>::max();
  bool inside = false;
  const size_t n = edges_.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2f& a = points_[i];
    const Eigen::Vector2f& e = edges_[i];
    float wx = q.x() - a.x(), wy = q.y() - a.y();
    float t = std::clamp((wx * e.x() + wy * e.y()) * invLengthSq_[i], 0.0f, 1.0f);
    float dx = wx - e.x() * t, dy = wy - e.y() * t;
    best = std::min(best, dx * dx + dy * dy);
    // Crossing number of a ray from q towards +r.
    const Eigen::Vector2f& b = points_[i + 1];
    if ((a.y() > q.y()) != (b.y() > q.y())) {
      float rCross = a.x() + (q.y() - a.y()) * e.x() / e.y();
      if (q.x() < rCross) inside = !inside;
    }
  }
  // The closing segment lies on the axis (r = 0 <= q.r), so a +r ray never crosses it.
  float d = std::sqrt(best);
  return inside ? -d : d;
}

Eigen::AlignedBox3f RevolvedProfile::bounds() const {
  return Eigen::AlignedBox3f(Eigen::Vector3f(-rMax_, yMin_, -rMax_), Eigen::Vector3f(rMax_, yMax_, rMax_));
}

}  // namespace dtf
