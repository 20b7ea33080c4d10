#include "core/data/revolved_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>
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
  const int nBins = std::clamp(static_cast<int>(edges_.size() / 3), 1, 64);
  binHeight_ = std::max((yMax_ - yMin_) / static_cast<float>(nBins), 1e-9f);
  bins_.assign(nBins, {});
  for (size_t i = 0; i < edges_.size(); ++i) {
    float y0 = std::min(points_[i].y(), points_[i + 1].y()), y1 = std::max(points_[i].y(), points_[i + 1].y());
    int b0 = std::clamp(static_cast<int>(std::floor((y0 - yMin_) / binHeight_)), 0, nBins - 1);
    int b1 = std::clamp(static_cast<int>(std::floor((y1 - yMin_) / binHeight_)), 0, nBins - 1);
    for (int b = b0; b <= b1; ++b) bins_[b].push_back(static_cast<int>(i));
  }
}

float RevolvedProfile::segmentDistanceSq(int i, const Eigen::Vector2f& q) const {
  const Eigen::Vector2f& a = points_[i];
  const Eigen::Vector2f& e = edges_[i];
  float wx = q.x() - a.x(), wy = q.y() - a.y();
  float t = std::clamp((wx * e.x() + wy * e.y()) * invLengthSq_[i], 0.0f, 1.0f);
  float dx = wx - e.x() * t, dy = wy - e.y() * t;
  return dx * dx + dy * dy;
}

float RevolvedProfile::distance2d(const Eigen::Vector2f& q) const {
  const int nBins = static_cast<int>(bins_.size());
  const float fy = (q.y() - yMin_) / binHeight_;
  const int home = std::clamp(static_cast<int>(std::floor(fy)), 0, nBins - 1);
  // Crossing number of a ray from q towards +r: only segments spanning q.y can cross it. The
  // closing segment lies on the axis (r = 0 <= q.r), so the ray never crosses it.
  bool inside = false;
  if (q.y() >= yMin_ && q.y() <= yMax_) {
    for (int i : bins_[home]) {
      const Eigen::Vector2f &a = points_[i], &b = points_[i + 1];
      if ((a.y() > q.y()) != (b.y() > q.y())) {
        float rCross = a.x() + (q.y() - a.y()) * edges_[i].x() / edges_[i].y();
        if (q.x() < rCross) inside = !inside;
      }
    }
  }
  float best = std::numeric_limits<float>::max();
  for (int i : bins_[home]) best = std::min(best, segmentDistanceSq(i, q));
  // The vertical gap to a bin only grows with its distance from home, so each side stops at the
  // first bin that is too far.
  bool lowOpen = true, highOpen = true;
  for (int step = 1; lowOpen || highOpen; ++step) {
    if (lowOpen) {
      const int b = home - step;
      const float gap = q.y() - (yMin_ + static_cast<float>(b + 1) * binHeight_);
      if (b < 0 || (gap > 0 && gap * gap >= best)) lowOpen = false;
      else for (int i : bins_[b]) best = std::min(best, segmentDistanceSq(i, q));
    }
    if (highOpen) {
      const int b = home + step;
      const float gap = (yMin_ + static_cast<float>(b) * binHeight_) - q.y();
      if (b >= nBins || (gap > 0 && gap * gap >= best)) highOpen = false;
      else for (int i : bins_[b]) best = std::min(best, segmentDistanceSq(i, q));
    }
  }
  float d = std::sqrt(best);
  return inside ? -d : d;
}

Eigen::AlignedBox3f RevolvedProfile::bounds() const {
  return Eigen::AlignedBox3f(Eigen::Vector3f(-rMax_, yMin_, -rMax_), Eigen::Vector3f(rMax_, yMax_, rMax_));
}

}  // namespace dtf
