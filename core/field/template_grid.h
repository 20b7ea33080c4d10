// The template network T(q, g) of one template code, sampled once on a regular grid and read back
// by trilinear interpolation. An instance's field is T(p + o, g) + ds with (o, ds) = D(p, v), so
// with the grid a point costs one network (D) instead of two: what brings a 64^3 re-mesh of an
// edited code near the viewer's frame budget on one core. The grid is built for one template
// code and reused for every deformation code of that category (the latent editor's case).
//
// Exact where it matters: grid points within reach of the surface (|T| <= L * cell diagonal at
// some level of a coarse-to-fine pass, like the sparse marching cubes) are network values;
// elsewhere, where T is far from zero, the values are trilinear from the coarser level (the same
// sign, roughly the same size). Between grid points the interpolation differs from the network
// by the curvature of T over a cell (0.011 at 128 cells over [-0.7, 0.7]): on the shipped field a
// 64^3 mesh moves by 0.02 to 0.08 of its cells on average (test
// FieldPlainEvaluatorShippedModel.TheSurfaceWalkAndTheTemplateGridKeepTheMesh).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/geometry/marching_cubes_grid.h"

namespace dtf::field {

struct TemplateGridOptions {
  int resolution = 128;     // cells per axis (a multiple of 16)
  float halfExtent = 0.7f;  // the cube [-b, b]^3 of template coordinates q = p + o
  float lipschitzBound = 1.5f;
};

class TemplateGrid {
 public:
  TemplateGrid() = default;
  // templateField: T(q, g) for the code g, batched; g is kept so that an evaluator can check it
  // is given the grid of its own template. Throws std::invalid_argument for a resolution that is
  // not a positive multiple of 16 or a non-positive extent.
  TemplateGrid(const BatchedField& templateField, std::vector<float> templateCode, const TemplateGridOptions& options = {});

  // Trilinear T at q; outside the cube q is clamped onto it (the template is far away there).
  float at(const Eigen::Vector3f& q) const;
  // The same for n points stored feature-major: x, y, z rows `stride` floats apart.
  void lookup(const float* q, size_t stride, size_t n, float* out) const;

  bool empty() const { return values_.empty(); }
  size_t networkEvaluations() const { return evaluations_; }  // the build's cost
  const TemplateGridOptions& options() const { return options_; }
  const std::vector<float>& templateCode() const { return templateCode_; }

 private:
  TemplateGridOptions options_;
  std::vector<float> templateCode_;
  int n_ = 0;  // grid points per axis
  std::vector<float> values_;
  size_t evaluations_ = 0;
};

}  // namespace dtf::field
