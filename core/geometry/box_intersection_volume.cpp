#include "core/geometry/box_intersection_volume.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

namespace dtf {

namespace {

struct Plane {
  Eigen::Vector3d n;  // outward unit normal
  double d;           // inside: n . x <= d
};

void appendBoxPlanes(const ObjectPose& box, std::vector<Plane>& planes) {
  for (int k = 0; k < 3; ++k)
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d n = sign * box.R.col(k).normalized();
      planes.push_back({n, n.dot(box.t) + box.size[k] / 2});
    }
}

}  // namespace

double boxIntersectionVolume(const ObjectPose& a, const ObjectPose& b) {
  std::vector<Plane> planes;
  appendBoxPlanes(a, planes);
  appendBoxPlanes(b, planes);
  const double eps = 1e-9 * std::max(1e-6, a.size.norm() + b.size.norm());

  // A face of a that lies on a face of b would be counted twice; keep one of each such pair.
  std::vector<bool> duplicate(planes.size(), false);
  for (size_t i = 0; i < planes.size(); ++i)
    for (size_t j = i + 1; j < planes.size(); ++j)
      if (planes[i].n.dot(planes[j].n) > 1 - 1e-12 && std::abs(planes[i].d - planes[j].d) <= eps) duplicate[j] = true;

  std::vector<Eigen::Vector3d> vertices;
  for (size_t i = 0; i < planes.size(); ++i)
    for (size_t j = i + 1; j < planes.size(); ++j)
      for (size_t k = j + 1; k < planes.size(); ++k) {
        Eigen::Matrix3d m;
        m.row(0) = planes[i].n;
        m.row(1) = planes[j].n;
        m.row(2) = planes[k].n;
        if (std::abs(m.determinant()) < 1e-12) continue;  // parallel planes meet nowhere
        const Eigen::Vector3d x = m.partialPivLu().solve(Eigen::Vector3d(planes[i].d, planes[j].d, planes[k].d));
        bool inside = true;
        for (const Plane& p : planes)
          if (p.n.dot(x) > p.d + eps) {
            inside = false;
            break;
          }
        if (inside) vertices.push_back(x);
      }
  if (vertices.size() < 4) return 0;

  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& v : vertices) centre += v;
  centre /= static_cast<double>(vertices.size());

  double volume = 0;
  for (size_t f = 0; f < planes.size(); ++f) {
    if (duplicate[f]) continue;
    const Plane& p = planes[f];
    std::vector<Eigen::Vector3d> face;
    for (const auto& v : vertices)
      if (std::abs(p.n.dot(v) - p.d) <= eps) face.push_back(v);
    if (face.size() < 3) continue;
    // Order the (convex) face polygon by angle about its mean, in a basis of the plane.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& v : face) mean += v;
    mean /= static_cast<double>(face.size());
    const Eigen::Vector3d u = p.n.unitOrthogonal(), w = p.n.cross(u);
    std::sort(face.begin(), face.end(), [&](const Eigen::Vector3d& l, const Eigen::Vector3d& r) {
      return std::atan2((l - mean).dot(w), (l - mean).dot(u)) < std::atan2((r - mean).dot(w), (r - mean).dot(u));
    });
    double area = 0;
    for (size_t i = 0; i < face.size(); ++i)
      area += (face[i] - mean).cross(face[(i + 1) % face.size()] - mean).dot(p.n);
    area = std::abs(area) / 2;
    volume += area * (p.d - p.n.dot(centre)) / 3;
  }
  return std::max(0.0, volume);
}

}  // namespace dtf
