#include "app/viewer/code_pca.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace dtf::viewer {

std::vector<float> CodePca::code(const std::vector<float>& coefficients) const {
  Eigen::VectorXf c = mean;
  for (int k = 0; k < components() && k < static_cast<int>(coefficients.size()); ++k)
    c += directions.col(k) * (stddev[k] * coefficients[static_cast<size_t>(k)]);
  return std::vector<float>(c.data(), c.data() + c.size());
}

std::vector<float> CodePca::coefficients(const std::vector<float>& code) const {
  std::vector<float> out(static_cast<size_t>(components()), 0.f);
  if (static_cast<long>(code.size()) != mean.size()) return out;
  const Eigen::VectorXf d = Eigen::Map<const Eigen::VectorXf>(code.data(), mean.size()) - mean;
  for (int k = 0; k < components(); ++k)
    out[static_cast<size_t>(k)] = stddev[k] > 0 ? directions.col(k).dot(d) / stddev[k] : 0.f;
  return out;
}

CodePca categoryCodePca(const field::FieldWeights& weights, Category category, int maxComponents) {
  const long dim = weights.deformCodes.cols();
  const std::vector<int> members = weights.instancesOf(category);
  CodePca pca;
  pca.mean = Eigen::VectorXf::Zero(dim);
  pca.directions.resize(dim, 0);
  if (members.empty()) return pca;
  Eigen::MatrixXf x(static_cast<long>(members.size()), dim);
  for (size_t i = 0; i < members.size(); ++i) x.row(static_cast<long>(i)) = weights.deformCodes.row(members[i]);
  pca.mean = x.colwise().mean().transpose();
  x.rowwise() -= pca.mean.transpose();
  const Eigen::MatrixXf covariance = x.transpose() * x / std::max<float>(1.f, static_cast<float>(members.size()) - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXf> solver(covariance);
  // Eigen sorts eigenvalues ascending; keep the largest, and only directions with variance (a
  // category of n instances spans at most n - 1).
  const int k = std::min<int>({maxComponents, static_cast<int>(dim), static_cast<int>(members.size()) - 1});
  pca.directions.resize(dim, std::max(0, k));
  pca.stddev.resize(std::max(0, k));
  for (int j = 0; j < k; ++j) {
    const long col = dim - 1 - j;
    pca.directions.col(j) = solver.eigenvectors().col(col);
    pca.stddev[j] = std::sqrt(std::max(0.f, solver.eigenvalues()[col]));
  }
  return pca;
}

}  // namespace dtf::viewer
