// The triangle mesh every layer passes around: positions, optional per-vertex normals and
// colours (same length as vertices when present, colours in 0..1), and counter-clockwise
// triangles seen from outside (so normals point out).
#pragma once
#include <Eigen/Core>
#include <vector>

namespace dtf {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Vector3f> colors;
  std::vector<Eigen::Vector3i> triangles;

  bool empty() const { return triangles.empty(); }
};

// A coloured point cloud (colours optional, 0..1).
struct PointCloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3f> colors;
};

}  // namespace dtf
