// The exact signed distance of a solid of revolution about the y axis, given its half cross-section
// as a 2D polyline in the (r, y) half-plane (r >= 0). The polyline starts and ends on the axis
// (r = 0); the solid is what the polyline encloses together with the axis. Because a point's
// nearest surface point lies in the point's own meridian plane, the 3D distance equals the 2D
// distance of (|p.xz|, p.y) to the polyline, with the axis segment excluded (it is not surface).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace dtf {

class RevolvedProfile {
 public:
  RevolvedProfile() = default;
  // points: (r, y) from one axis point to another, r >= 0; the first and last have r = 0.
  // The polygon closed along the axis must not intersect itself.
  explicit RevolvedProfile(std::vector<Eigen::Vector2f> points);

  // Signed distance of the 2D point q = (r, y), r >= 0: negative inside the cross-section.
  float distance2d(const Eigen::Vector2f& q) const;
  float operator()(const Eigen::Vector3f& p) const {
    return distance2d({std::sqrt(p.x() * p.x() + p.z() * p.z()), p.y()});
  }
  // Exact bounding box of the solid.
  Eigen::AlignedBox3f bounds() const;
  const std::vector<Eigen::Vector2f>& points() const { return points_; }

 private:
  std::vector<Eigen::Vector2f> points_;
  std::vector<Eigen::Vector2f> edges_;      // points_[i+1] - points_[i]
  std::vector<float> invLengthSq_;          // 1 / |edge|^2
  float rMax_ = 0, yMin_ = 0, yMax_ = 0;
  // Segments bucketed by height: the point's own bin gives its crossings, and the distance search
  // widens bin by bin only while a bin could still hold a closer segment.
  float binHeight_ = 1;
  std::vector<std::vector<int>> bins_;
  float segmentDistanceSq(int i, const Eigen::Vector2f& q) const;
};

}  // namespace dtf
