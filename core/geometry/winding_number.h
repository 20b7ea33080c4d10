// Generalised winding numbers (Jacobson, Kavan and Sorkine-Hornung, "Robust Inside-Outside
// Segmentation using Generalized Winding Numbers", SIGGRAPH 2013): w(q) = sum over triangles of
// their signed solid angle seen from q, divided by 4 pi. For a closed, consistently oriented mesh
// it is exactly 1 inside and 0 outside; for a mesh with holes, gaps, inner faces or duplicated
// faces it degrades smoothly (about 1/2 across a hole's opening), so "w >= 0.5" is a robust inside
// test for the real-world models of obj_models (ShapeNet: not watertight, inner faces, holes).
//
// Why not the alternatives: ray parity (count crossings along a ray) flips the sign of everything
// behind a hole or an inner face, along whole rays, so one defect spoils a whole streak of
// samples; visibility from many directions (a point is outside if some camera sees it) calls
// every point inside a cup, a bowl or a mug's cavity "inside" when the opening is narrow for the
// camera set, and needs a renderer in core. The winding number is a local, per-point quantity
// with no parameters beyond the 0.5 threshold.
//
// Speed: the tree of Barill, Dickson, Schmidt, Levin and Jacobson ("Fast Winding Numbers for Soups
// and Clouds", SIGGRAPH 2018): each TriangleBvh node stores its area-weighted normal sum and
// centroid and its second-order moment; a node whose centroid is farther than `beta` times its
// radius from the query contributes through its Taylor expansion to second order, as theirs does,
// nearer nodes are opened and their leaves summed exactly (van Oosterom and Strackee's solid angle).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/geometry/triangle_bvh.h"
#include "core/geometry/triangle_mesh.h"

namespace dtf {

// The signed solid angle of triangle (a, b, c) seen from q, over 4 pi: positive when q is on the
// side the counter-clockwise normal points away from (inside a closed outward mesh).
double triangleWindingNumber(const Eigen::Vector3d& q, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c);

// The exact sum over every triangle (the reference; O(triangles) per query).
double exactWindingNumber(const TriangleMesh& mesh, const Eigen::Vector3f& q);

class WindingNumberIndex {
 public:
  // beta: far-field acceptance (Barill et al. use 2; larger is slower and more exact).
  // Keeps a reference to the mesh (it must outlive the index).
  explicit WindingNumberIndex(const TriangleMesh& mesh, double beta = 2.0);

  double windingNumber(const Eigen::Vector3f& q) const;
  // Many queries, split over `threads` threads (the result does not depend on the count).
  std::vector<float> windingNumbers(const std::vector<Eigen::Vector3f>& queries, int threads = 1) const;
  // w >= 0.5.
  bool inside(const Eigen::Vector3f& q) const { return windingNumber(q) >= 0.5; }

  const TriangleBvh& tree() const { return bvh_; }

 private:
  const TriangleMesh& mesh_;
  TriangleBvh bvh_;
  double beta_;
  std::vector<Eigen::Vector3d> nodeNormal_;    // sum over the node's triangles of area * unit normal
  std::vector<Eigen::Vector3d> nodeCentroid_;  // area-weighted centroid
  std::vector<double> nodeRadius_;             // radius of the ball about the centroid holding the node's box
  std::vector<Eigen::Matrix3d> nodeSecond_;    // sum of (triangle centroid - node centroid) (area * normal)^T
};

}  // namespace dtf
