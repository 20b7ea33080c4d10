// Small fixed meshes and clouds for the render tests.
#pragma once
#include <Eigen/Geometry>
#include <cmath>
#include <map>

#include "core/geometry/triangle_mesh.h"

namespace dtf::render::test {

// Unit sphere from a subdivided icosahedron; colours from the normal (so shading errors show).
inline TriangleMesh icosphere(int subdivisions) {
  const float t = (1.f + std::sqrt(5.f)) / 2.f;
  TriangleMesh m;
  m.vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  m.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (auto& v : m.vertices) v.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      return midpoints[key] = static_cast<int>(m.vertices.size()) - 1;
    };
    std::vector<Eigen::Vector3i> next;
    for (const auto& f : m.triangles) {
      int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      next.insert(next.end(), {{f[0], ab, ca}, {f[1], bc, ab}, {f[2], ca, bc}, {ab, bc, ca}});
    }
    m.triangles = next;
  }
  m.normals = m.vertices;
  for (const auto& v : m.vertices) m.colors.push_back((v * 0.4f).array() + 0.5f);
  return m;
}

inline Eigen::Matrix4f pose(const Eigen::Vector3f& axisAngle, const Eigen::Vector3f& t, float scale = 1.f) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  float angle = axisAngle.norm();
  Eigen::Matrix3f R = angle > 0 ? Eigen::AngleAxisf(angle, axisAngle / angle).toRotationMatrix()
                                : Eigen::Matrix3f::Identity();
  m.topLeftCorner<3, 3>() = scale * R;
  m.topRightCorner<3, 1>() = t;
  return m;
}

}  // namespace dtf::render::test
