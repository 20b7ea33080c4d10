#include "core/geometry/chamfer_distance.h"

#include <nanoflann.hpp>
#include <stdexcept>

namespace dtf {

namespace {

// nanoflann's dataset interface over a vector of points (no copy).
struct PointSetAdaptor {
  const std::vector<Eigen::Vector3f>& points;
  size_t kdtree_get_point_count() const { return points.size(); }
  float kdtree_get_pt(size_t i, size_t dim) const { return points[i][static_cast<int>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, PointSetAdaptor>,
                                                   PointSetAdaptor, 3, size_t>;

}  // namespace

std::vector<double> nearestSquaredDistances(const std::vector<Eigen::Vector3f>& points,
                                            const std::vector<Eigen::Vector3f>& queries) {
  if (points.empty()) throw std::invalid_argument("nearestSquaredDistances: empty point set");
  PointSetAdaptor adaptor{points};
  KdTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  std::vector<double> out(queries.size());
  for (size_t i = 0; i < queries.size(); ++i) {
    size_t index = 0;
    float distanceSq = 0;
    tree.knnSearch(queries[i].data(), 1, &index, &distanceSq);
    // Recompute in double from the found neighbour: nanoflann's float accumulator loses digits.
    out[i] = (queries[i].cast<double>() - points[index].cast<double>()).squaredNorm();
  }
  return out;
}

ChamferResult chamferDistance(const std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("chamferDistance: empty point set");
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  ChamferResult r;
  r.aToB = mean(nearestSquaredDistances(b, a));
  r.bToA = mean(nearestSquaredDistances(a, b));
  return r;
}

}  // namespace dtf
