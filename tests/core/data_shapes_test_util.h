// Mesh checks shared by the category-shape tests: watertightness, degenerate triangles, and a
// brute-force inside test and point-to-mesh distance to compare the analytic SDF against.
#pragma once
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "core/geometry/triangle_mesh.h"

namespace dtf::test {

// Empty when every undirected edge is in exactly two triangles, once in each direction
// (a closed, consistently oriented surface); otherwise what is wrong with the first bad edge.
inline std::string watertightProblem(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    if (count != 1) return "directed edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) +
                           " used " + std::to_string(count) + " times (inconsistent orientation or non-manifold)";
    auto it = directed.find({edge.second, edge.first});
    if (it == directed.end()) return "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " is a border";
  }
  return {};
}

inline double triangleArea(const TriangleMesh& mesh, const Eigen::Vector3i& t) {
  Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                  c = mesh.vertices[t[2]].cast<double>();
  return 0.5 * (b - a).cross(c - a).norm();
}

// Parity of the crossings of a ray from p along dir (Moller-Trumbore).
inline bool insideByRay(const TriangleMesh& mesh, const Eigen::Vector3d& p, const Eigen::Vector3d& dir) {
  int crossings = 0;
  for (const auto& t : mesh.triangles) {
    Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                    c = mesh.vertices[t[2]].cast<double>();
    Eigen::Vector3d e1 = b - a, e2 = c - a, h = dir.cross(e2);
    double det = e1.dot(h);
    if (std::abs(det) < 1e-18) continue;
    Eigen::Vector3d s = p - a;
    double u = s.dot(h) / det;
    if (u < 0 || u > 1) continue;
    Eigen::Vector3d q = s.cross(e1);
    double v = dir.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    if (e2.dot(q) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

// Majority of three rays in unrelated directions, so that a ray grazing an edge cannot decide.
inline bool insideMesh(const TriangleMesh& mesh, const Eigen::Vector3f& p) {
  const Eigen::Vector3d dirs[3] = {Eigen::Vector3d(0.31, 0.89, 0.33).normalized(),
                                   Eigen::Vector3d(-0.77, 0.21, 0.6).normalized(),
                                   Eigen::Vector3d(0.12, -0.52, -0.85).normalized()};
  int votes = 0;
  for (const auto& d : dirs) votes += insideByRay(mesh, p.cast<double>(), d);
  return votes >= 2;
}

inline double pointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c) {
  // Project onto the plane; inside the triangle that is the answer, otherwise the nearest edge.
  Eigen::Vector3d n = (b - a).cross(c - a);
  double n2 = n.squaredNorm();
  if (n2 > 0) {
    Eigen::Vector3d q = p - n * (n.dot(p - a) / n2);
    double w0 = (b - q).cross(c - q).dot(n), w1 = (c - q).cross(a - q).dot(n), w2 = (a - q).cross(b - q).dot(n);
    if (w0 >= 0 && w1 >= 0 && w2 >= 0) return (p - q).norm();
  }
  auto seg = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    Eigen::Vector3d e = v - u;
    double t = e.squaredNorm() > 0 ? std::clamp((p - u).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
    return (p - u - e * t).norm();
  };
  return std::min({seg(a, b), seg(b, c), seg(c, a)});
}

inline double distanceToMesh(const TriangleMesh& mesh, const Eigen::Vector3f& pf) {
  Eigen::Vector3d p = pf.cast<double>();
  double best = 1e30;
  for (const auto& t : mesh.triangles)
    best = std::min(best, pointTriangleDistance(p, mesh.vertices[t[0]].cast<double>(), mesh.vertices[t[1]].cast<double>(),
                                                mesh.vertices[t[2]].cast<double>()));
  return best;
}

}  // namespace dtf::test
