// The main directions of variation of a category's deformation codes: a PCA of the v of the
// field's training instances of that category. The latent-code editor's sliders move a code
// along these directions, in units of each direction's standard deviation.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "core/field/field_weights.h"

namespace dtf::viewer {

struct CodePca {
  Eigen::VectorXf mean;        // Cv
  Eigen::MatrixXf directions;  // Cv x K, orthonormal columns, largest variance first
  Eigen::VectorXf stddev;      // K

  int components() const { return static_cast<int>(stddev.size()); }
  // mean + directions * (stddev .* coefficients)
  std::vector<float> code(const std::vector<float>& coefficients) const;
  // The coefficients of `code`'s projection (what the sliders show for a predicted code).
  std::vector<float> coefficients(const std::vector<float>& code) const;
};

// At most maxComponents directions (fewer when the category has fewer instances); a category
// without training instances gets a zero mean and no directions.
CodePca categoryCodePca(const field::FieldWeights& weights, Category category, int maxComponents = 6);

}  // namespace dtf::viewer
