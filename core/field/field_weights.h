// The deformable template field's weights as plain matrices, read from the `.dtfw` file that
// `dtf field export` writes (format: nets/field/weights_format.md). This is what lets the
// viewer and the mesh benchmark evaluate the field without libtorch (core/field/field_evaluator.h).
#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "core/common/category.h"

namespace dtf::field {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// One coordinate-and-code MLP: x = [p, c]; hidden layers relu(W h + b), the skip layer takes
// [h, x]; the last layer is linear.
struct MlpWeights {
  int codeDim = 0;
  int skipLayer = -1;
  std::vector<RowMatrix> weights;  // [out x in]
  std::vector<Eigen::VectorXf> biases;
  int outputDim() const { return weights.empty() ? 0 : static_cast<int>(weights.back().rows()); }
};

struct FieldWeights {
  MlpWeights templateNet;   // T(p, z) -> s
  MlpWeights deformNet;     // D(p, v) -> (o, ds)
  RowMatrix categoryCodes;  // g: 6 x Cz, kCategories order
  RowMatrix templateCodes;  // z: I x Cz (stage 1, the DeepSDF-style codes)
  RowMatrix deformCodes;    // v: I x Cv
  std::vector<std::string> instanceNames;
  std::vector<Category> instanceCategories;
  float sdfClamp = 0.1f;

  int instanceIndex(const std::string& name) const;  // -1 when unknown
  std::vector<int> instancesOf(Category category) const;
};

// Throws InputError naming the file and what is wrong: missing, not a .dtfw file, a header that
// is not the expected JSON, layer shapes that do not chain, or fewer (or more) bytes than the
// header promises.
FieldWeights readFieldWeights(const std::filesystem::path& file);
// The same from the file's bytes; `where` names the source in the errors.
FieldWeights parseFieldWeights(const std::string& bytes, const std::string& where);

}  // namespace dtf::field
