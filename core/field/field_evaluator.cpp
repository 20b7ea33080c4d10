#include "core/field/field_evaluator.h"

#include <algorithm>

#include "core/common/error.h"

namespace dtf::field {
namespace {

constexpr long kBlock = 512;  // points per matrix product: big enough for GEMM, small enough for cache

Eigen::Matrix3Xf toMatrix(const std::vector<Eigen::Vector3f>& points, size_t begin, size_t end) {
  Eigen::Matrix3Xf m(3, static_cast<long>(end - begin));
  for (size_t i = begin; i < end; ++i) m.col(static_cast<long>(i - begin)) = points[i];
  return m;
}

}  // namespace

PreparedMlp::PreparedMlp(const MlpWeights& mlp, const std::vector<float>& code) {
  const Eigen::Map<const Eigen::VectorXf> c(code.data(), static_cast<long>(code.size()));
  const size_t n = mlp.weights.size();
  long previous = 0;
  for (size_t i = 0; i < n; ++i) {
    const RowMatrix& w = mlp.weights[i];
    const bool last = i + 1 == n;
    const bool takesInput = i == 0 || (!last && static_cast<int>(i) == mlp.skipLayer);
    Layer layer;
    layer.relu = !last;
    const long hidden = i == 0 ? 0 : previous;
    if (hidden > 0) layer.hiddenWeights = w.leftCols(hidden);
    layer.bias = mlp.biases[i];
    if (takesInput) {
      layer.pointWeights = w.middleCols(hidden, 3);
      layer.bias += w.middleCols(hidden + 3, mlp.codeDim) * c;
    }
    previous = w.rows();
    layers_.push_back(std::move(layer));
  }
}

Eigen::MatrixXf PreparedMlp::forward(const Eigen::Matrix3Xf& points) const {
  Eigen::MatrixXf h, next;
  for (const Layer& layer : layers_) {
    if (layer.hiddenWeights.size() > 0) {
      next.noalias() = layer.hiddenWeights * h;
      if (layer.pointWeights.size() > 0) next.noalias() += layer.pointWeights * points;
    } else {
      next.noalias() = layer.pointWeights * points;
    }
    next.colwise() += layer.bias;
    if (layer.relu) next = next.cwiseMax(0.f);
    std::swap(h, next);
  }
  return h;
}

FieldEvaluator::FieldEvaluator(const FieldWeights& weights, const ShapeCode& code) : code_(code) {
  if (static_cast<int>(code.templateCode.size()) != weights.templateNet.codeDim)
    throw InputError("shape code", "template code has " + std::to_string(code.templateCode.size()) +
                                       " values, the field expects " + std::to_string(weights.templateNet.codeDim));
  if (code.deformed && static_cast<int>(code.deformCode.size()) != weights.deformNet.codeDim)
    throw InputError("shape code", "deformation code has " + std::to_string(code.deformCode.size()) +
                                       " values, the field expects " + std::to_string(weights.deformNet.codeDim));
  template_ = PreparedMlp(weights.templateNet, code.templateCode);
  if (code.deformed) deform_ = PreparedMlp(weights.deformNet, code.deformCode);
}

void FieldEvaluator::evaluateBlock(const Eigen::Matrix3Xf& p, float* sdf, Eigen::Matrix3Xf* offsets) const {
  if (!code_.deformed) {
    const Eigen::MatrixXf s = template_.forward(p);
    std::copy(s.data(), s.data() + s.size(), sdf);
    if (offsets) offsets->setZero(3, p.cols());
    return;
  }
  const Eigen::MatrixXf d = deform_.forward(p);  // 4 x N: o, ds
  const Eigen::Matrix3Xf q = p + d.topRows(3);
  const Eigen::MatrixXf s = template_.forward(q);
  for (long i = 0; i < p.cols(); ++i) sdf[i] = s(0, i) + d(3, i);
  if (offsets) *offsets = d.topRows(3);
}

void FieldEvaluator::sdf(const std::vector<Eigen::Vector3f>& points, std::vector<float>& out) const {
  out.resize(points.size());
  for (size_t begin = 0; begin < points.size(); begin += kBlock) {
    const size_t end = std::min(points.size(), begin + kBlock);
    evaluateBlock(toMatrix(points, begin, end), out.data() + begin, nullptr);
  }
}

std::vector<Eigen::Vector3f> FieldEvaluator::templateCoordinates(const std::vector<Eigen::Vector3f>& points) const {
  std::vector<Eigen::Vector3f> out(points.size());
  std::vector<float> sdf(kBlock);
  Eigen::Matrix3Xf offsets;
  for (size_t begin = 0; begin < points.size(); begin += kBlock) {
    const size_t end = std::min(points.size(), begin + kBlock);
    const Eigen::Matrix3Xf p = toMatrix(points, begin, end);
    evaluateBlock(p, sdf.data(), &offsets);
    for (size_t i = begin; i < end; ++i) out[i] = points[i] + offsets.col(static_cast<long>(i - begin));
  }
  return out;
}

BatchedField FieldEvaluator::batched() const {
  return [this](const std::vector<Eigen::Vector3f>& pts, std::vector<float>& out) { sdf(pts, out); };
}

}  // namespace dtf::field
