// Evaluates the deformable template field for one shape code on the CPU with Eigen, without
// libtorch: the viewer's latent-code editor and interpolation re-mesh on every slider move, and
// the code's share of each layer (W_code * code, a constant per shape) is folded into the biases
// once, so a point costs only its coordinate's share of the first and skip layers.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/field/field_weights.h"
#include "core/field/shape_code.h"
#include "core/geometry/marching_cubes_grid.h"

namespace dtf::field {

// One MLP with its code fixed.
class PreparedMlp {
 public:
  PreparedMlp() = default;
  PreparedMlp(const MlpWeights& mlp, const std::vector<float>& code);
  // points: 3 x N; returns outputDim x N.
  Eigen::MatrixXf forward(const Eigen::Matrix3Xf& points) const;

 private:
  struct Layer {
    Eigen::MatrixXf hiddenWeights;  // out x previous width (empty for layer 0)
    Eigen::MatrixXf pointWeights;   // out x 3 (empty unless layer 0 or the skip layer)
    Eigen::VectorXf bias;           // b + W_code * code
    bool relu = true;
  };
  std::vector<Layer> layers_;
};

class FieldEvaluator {
 public:
  // Throws InputError when the code's lengths do not match the weights.
  FieldEvaluator(const FieldWeights& weights, const ShapeCode& code);

  // SDF of each point (resized to points.size()).
  void sdf(const std::vector<Eigen::Vector3f>& points, std::vector<float>& out) const;
  // Dense correspondence: p + o(p, v) for each point (p itself for an undeformed code).
  std::vector<Eigen::Vector3f> templateCoordinates(const std::vector<Eigen::Vector3f>& points) const;
  // The callback the marching cubes take.
  BatchedField batched() const;
  const ShapeCode& code() const { return code_; }

 private:
  // sdf (and, when offsets is given, o) for one block of points.
  void evaluateBlock(const Eigen::Matrix3Xf& p, float* sdf, Eigen::Matrix3Xf* offsets) const;
  ShapeCode code_;
  PreparedMlp template_, deform_;
};

}  // namespace dtf::field
