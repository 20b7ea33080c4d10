#include "core/geometry/winding_number.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/common/parallel_for.h"

namespace dtf {

namespace {
constexpr double kInv4Pi = 1.0 / (4.0 * M_PI);
}

double triangleWindingNumber(const Eigen::Vector3d& q, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c) {
  const Eigen::Vector3d A = a - q, B = b - q, C = c - q;
  const double la = A.norm(), lb = B.norm(), lc = C.norm();
  const double numerator = A.dot(B.cross(C));
  const double denominator = la * lb * lc + A.dot(B) * lc + B.dot(C) * la + C.dot(A) * lb;
  // van Oosterom and Strackee (1983): the solid angle is 2 atan2(numerator, denominator).
  return 2.0 * std::atan2(numerator, denominator) * kInv4Pi;
}

double exactWindingNumber(const TriangleMesh& mesh, const Eigen::Vector3f& q) {
  const Eigen::Vector3d qd = q.cast<double>();
  double w = 0;
  for (const auto& t : mesh.triangles)
    w += triangleWindingNumber(qd, mesh.vertices[t[0]].cast<double>(), mesh.vertices[t[1]].cast<double>(),
                               mesh.vertices[t[2]].cast<double>());
  return w;
}

WindingNumberIndex::WindingNumberIndex(const TriangleMesh& mesh, double beta) : mesh_(mesh), bvh_(mesh), beta_(beta) {
  const auto& nodes = bvh_.nodes();
  const size_t n = nodes.size();
  nodeNormal_.assign(n, Eigen::Vector3d::Zero());
  nodeCentroid_.assign(n, Eigen::Vector3d::Zero());
  nodeRadius_.assign(n, 0.0);
  nodeSecond_.assign(n, Eigen::Matrix3d::Zero());
  std::vector<double> area(n, 0.0);
  std::vector<Eigen::Vector3d> weighted(n, Eigen::Vector3d::Zero());
  // Children have larger indices than their parent (pre-order build): one pass from the back.
  for (size_t i = n; i-- > 0;) {
    const auto& node = nodes[i];
    if (node.leaf()) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const auto& t = mesh.triangles[bvh_.order()[k]];
        const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                              c = mesh.vertices[t[2]].cast<double>();
        const Eigen::Vector3d cross = (b - a).cross(c - a);
        const double triangleArea = 0.5 * cross.norm();
        nodeNormal_[i] += 0.5 * cross;  // area times unit normal
        area[i] += triangleArea;
        weighted[i] += triangleArea * (a + b + c) / 3.0;
      }
    } else {
      for (int child : {node.left, node.right}) {
        nodeNormal_[i] += nodeNormal_[child];
        area[i] += area[child];
        weighted[i] += weighted[child];
      }
    }
    const Eigen::Vector3d lo = node.lo.cast<double>(), hi = node.hi.cast<double>();
    nodeCentroid_[i] = area[i] > 0 ? Eigen::Vector3d(weighted[i] / area[i]) : Eigen::Vector3d(0.5 * (lo + hi));
    // Second-order moment about the centroid, sum over triangles of (c_t - centroid) (area n_t)^T:
    // exact for flat triangles, since their normal is constant and the integral of x is area * c_t.
    if (node.leaf()) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const auto& t = mesh.triangles[bvh_.order()[k]];
        const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                              c = mesh.vertices[t[2]].cast<double>();
        nodeSecond_[i] += ((a + b + c) / 3.0 - nodeCentroid_[i]) * (0.5 * (b - a).cross(c - a)).transpose();
      }
    } else {
      for (int child : {node.left, node.right})
        nodeSecond_[i] += nodeSecond_[child] + (nodeCentroid_[child] - nodeCentroid_[i]) * nodeNormal_[child].transpose();
    }
    // The farthest box corner from the centroid bounds every triangle point of the node.
    const Eigen::Vector3d far = (nodeCentroid_[i] - lo).cwiseAbs().cwiseMax((hi - nodeCentroid_[i]).cwiseAbs());
    nodeRadius_[i] = far.norm();
  }
}

double WindingNumberIndex::windingNumber(const Eigen::Vector3f& q) const {
  const auto& nodes = bvh_.nodes();
  if (nodes.empty()) return 0;
  const Eigen::Vector3d qd = q.cast<double>();
  double w = 0;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const int i = stack[--top];
    const auto& node = nodes[i];
    const Eigen::Vector3d d = nodeCentroid_[i] - qd;
    const double r = d.norm();
    if (r > beta_ * nodeRadius_[i]) {
      // Far field: the Taylor expansion about the centroid of the kernel f(x) = (x - q) / |x - q|^3
      // integrated against the normals: N . f + trace(J M), J = df/dx = I / r^3 - 3 d d^T / r^5.
      const double r3 = r * r * r, r5 = r3 * r * r;
      const Eigen::Matrix3d& M = nodeSecond_[i];
      w += (nodeNormal_[i].dot(d) / r3 + M.trace() / r3 - 3.0 * d.dot(M * d) / r5) * kInv4Pi;
      continue;
    }
    if (node.leaf()) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const auto& t = mesh_.triangles[bvh_.order()[k]];
        w += triangleWindingNumber(qd, mesh_.vertices[t[0]].cast<double>(), mesh_.vertices[t[1]].cast<double>(),
                                   mesh_.vertices[t[2]].cast<double>());
      }
      continue;
    }
    stack[top++] = node.left;
    stack[top++] = node.right;
  }
  return w;
}

std::vector<float> WindingNumberIndex::windingNumbers(const std::vector<Eigen::Vector3f>& queries, int threads) const {
  std::vector<float> out(queries.size());
  parallelFor(static_cast<int>(queries.size()), threads,
              [&](int i) { out[i] = static_cast<float>(windingNumber(queries[i])); });
  return out;
}

}  // namespace dtf
