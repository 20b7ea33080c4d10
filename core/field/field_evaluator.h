// Evaluates the deformable template field for one shape code on the CPU without libtorch: the
// viewer's latent-code editor and interpolation re-mesh on every slider move, and the code's share of each layer (W_code * code, a constant per shape) is folded into the biases
// once, so a point costs only its coordinate's share of the first and skip layers.
#pragma once
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/field/dense_layer.h"
#include "core/field/field_weights.h"
#include "core/field/shape_code.h"
#include "core/field/template_grid.h"
#include "core/geometry/marching_cubes_grid.h"

namespace dtf::field {

// Activations of one block of points, reused across blocks (one per evaluating thread).
struct MlpScratch {
  std::vector<float> a, b;
};

// One MLP with its code fixed, evaluated with dense_layer.h's kernel.
class PreparedMlp {
 public:
  PreparedMlp() = default;
  PreparedMlp(const MlpWeights& mlp, const std::vector<float>& code);
  // points: 3 rows of `columns` floats (feature-major, columns a multiple of 32). Returns the
  // outputs, outputDim() rows of `columns`, inside `scratch` (valid until its next use).
  const float* forward(const float* points, size_t columns, MlpScratch& scratch) const;
  int outputDim() const { return layers_.empty() ? 0 : layers_.back().shape.outputs; }

 private:
  struct Layer {
    DenseLayerShape shape;       // inputs = previous width (+ 3 when the layer takes the point)
    std::vector<float> weights;  // row-major [hidden | point] columns; the code's share is in bias
    std::vector<float> bias;     // b + W_code * code
    bool takesPoint = false;
  };
  std::vector<Layer> layers_;
  size_t widestInput_ = 0;
};

class FieldEvaluator {
 public:
  // Throws InputError when the code's lengths do not match the weights.
  FieldEvaluator(const FieldWeights& weights, const ShapeCode& code);
  // The same reading T(p + o, g) from a grid of T for the code's template (template_grid.h)
  // instead of the network: half the cost per point of a deformed code, at the grid's small
  // interpolation error. Template-only codes still use the network. Throws InputError when the
  // grid was built for another template code.
  FieldEvaluator(const FieldWeights& weights, const ShapeCode& code, std::shared_ptr<const TemplateGrid> templateGrid);

  // A grid of T for this template code: 2.3e5 to 4e5 network evaluations at 128^3 on the
  // shipped field (0.5 to 1 s on one core). threads: the network split over that many.
  static std::shared_ptr<const TemplateGrid> buildTemplateGrid(const FieldWeights& weights,
                                                               const std::vector<float>& templateCode,
                                                               const TemplateGridOptions& options = {},
                                                               int threads = 1);

  // SDF of each point (resized to points.size()).
  void sdf(const std::vector<Eigen::Vector3f>& points, std::vector<float>& out) const;
  // Dense correspondence: p + o(p, v) for each point (p itself for an undeformed code).
  std::vector<Eigen::Vector3f> templateCoordinates(const std::vector<Eigen::Vector3f>& points) const;
  // The callback the marching cubes take.
  BatchedField batched() const;
  const ShapeCode& code() const { return code_; }

 private:
  // sdf (and, when offsets is given, o) for points[begin, end).
  void evaluateBlock(const std::vector<Eigen::Vector3f>& points, size_t begin, size_t end, float* sdf,
                     Eigen::Vector3f* offsets, MlpScratch& scratch, std::vector<float>& block) const;
  ShapeCode code_;
  PreparedMlp template_, deform_;
  std::shared_ptr<const TemplateGrid> grid_;  // null: T from the network
};

// The field's batched callback with each batch split into `threads` parts evaluated
// concurrently (the marching cubes' and the template grid's callback).
BatchedField threadedField(const FieldEvaluator& field, int threads);

}  // namespace dtf::field
