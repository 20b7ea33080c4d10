// A bounding-volume hierarchy over a triangle soup, for the queries that must see every triangle
// at any distance (the unsigned distance of an SDF sample far from the surface, the near field of
// the winding number): a binary tree of axis-aligned boxes built by median split along the longest
// axis, leaves of at most kLeafSize triangles. Only positions and triangles are used: open,
// non-manifold and self-intersecting meshes are fine.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/geometry/triangle_mesh.h"

namespace dtf {

class TriangleBvh {
 public:
  static constexpr int kLeafSize = 8;
  struct Node {
    Eigen::Vector3f lo, hi;  // box of the node's triangles
    int first = 0, count = 0;  // leaf: triangles order()[first .. first + count)
    int left = -1, right = -1; // inner node: children (count == 0)
    bool leaf() const { return left < 0; }
  };

  // Keeps a reference to the mesh (it must outlive the tree). Degenerate triangles are kept
  // (they have a distance too); an empty mesh gives an empty tree.
  explicit TriangleBvh(const TriangleMesh& mesh);

  // Distance from p to the nearest triangle (+infinity for an empty mesh); `closest`, when given,
  // receives the nearest surface point and `triangle` its triangle's index.
  float distance(const Eigen::Vector3f& p, Eigen::Vector3f* closest = nullptr, int* triangle = nullptr) const;

  const std::vector<Node>& nodes() const { return nodes_; }   // nodes()[0] is the root
  const std::vector<int>& order() const { return order_; }    // triangle indices, leaf by leaf
  const TriangleMesh& mesh() const { return mesh_; }

 private:
  int build(int first, int count, std::vector<Eigen::Vector3f>& centroids);
  const TriangleMesh& mesh_;
  std::vector<Node> nodes_;
  std::vector<int> order_;
};

}  // namespace dtf
