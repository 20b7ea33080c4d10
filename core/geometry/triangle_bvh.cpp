#include "core/geometry/triangle_bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/geometry/mesh_distance.h"

namespace dtf {

TriangleBvh::TriangleBvh(const TriangleMesh& mesh) : mesh_(mesh) {
  const int n = static_cast<int>(mesh.triangles.size());
  if (n == 0) return;
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  std::vector<Eigen::Vector3f> centroids(n);
  for (int i = 0; i < n; ++i) {
    const auto& t = mesh.triangles[i];
    centroids[i] = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0f;
  }
  nodes_.reserve(2 * (n / kLeafSize + 1));
  build(0, n, centroids);
}

int TriangleBvh::build(int first, int count, std::vector<Eigen::Vector3f>& centroids) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = -lo;
  Eigen::Vector3f clo = lo, chi = hi;
  for (int k = first; k < first + count; ++k) {
    const auto& t = mesh_.triangles[order_[k]];
    for (int c = 0; c < 3; ++c) {
      lo = lo.cwiseMin(mesh_.vertices[t[c]]);
      hi = hi.cwiseMax(mesh_.vertices[t[c]]);
    }
    clo = clo.cwiseMin(centroids[order_[k]]);
    chi = chi.cwiseMax(centroids[order_[k]]);
  }
  nodes_[index].lo = lo;
  nodes_[index].hi = hi;
  if (count <= kLeafSize) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  int axis = 0;
  (chi - clo).maxCoeff(&axis);
  const int mid = first + count / 2;
  // Ties broken by index so that the tree (and so every float sum over it) is deterministic.
  std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count, [&](int a, int b) {
    if (centroids[a][axis] != centroids[b][axis]) return centroids[a][axis] < centroids[b][axis];
    return a < b;
  });
  const int left = build(first, mid - first, centroids);
  const int right = build(mid, first + count - mid, centroids);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

namespace {
float boxDistanceSquared(const Eigen::Vector3f& p, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  const Eigen::Vector3f d = (lo - p).cwiseMax(p - hi).cwiseMax(Eigen::Vector3f::Zero());
  return d.squaredNorm();
}
}  // namespace

float TriangleBvh::distance(const Eigen::Vector3f& p, Eigen::Vector3f* closest, int* triangle) const {
  float best = std::numeric_limits<float>::infinity();
  if (nodes_.empty()) return best;
  Eigen::Vector3f bestPoint = p;
  int bestTriangle = -1;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (boxDistanceSquared(p, node.lo, node.hi) >= best) continue;
    if (node.leaf()) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const auto& t = mesh_.triangles[order_[k]];
        const Eigen::Vector3f q = closestPointOnTriangle(p, mesh_.vertices[t[0]], mesh_.vertices[t[1]], mesh_.vertices[t[2]]);
        const float d2 = (q - p).squaredNorm();
        if (d2 < best) {
          best = d2;
          bestPoint = q;
          bestTriangle = order_[k];
        }
      }
      continue;
    }
    // Nearer child last so that it is popped first and tightens `best` early.
    const Node& l = nodes_[node.left];
    const Node& r = nodes_[node.right];
    const float dl = boxDistanceSquared(p, l.lo, l.hi), dr = boxDistanceSquared(p, r.lo, r.hi);
    if (dl < dr) {
      stack[top++] = node.right;
      stack[top++] = node.left;
    } else {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  if (closest) *closest = bestPoint;
  if (triangle) *triangle = bestTriangle;
  return std::sqrt(best);
}

}  // namespace dtf
