#include "core/field/field_evaluator.h"

#include <algorithm>
#include <thread>

#include "core/common/error.h"

namespace dtf::field {
namespace {

constexpr size_t kBlock = 512;  // points per layer pass: the activations (~100 x 512 floats) stay in L2
constexpr size_t kLanes = 32;   // dense_layer.h's column multiple

size_t padded(size_t n) { return (n + kLanes - 1) / kLanes * kLanes; }

}  // namespace

PreparedMlp::PreparedMlp(const MlpWeights& mlp, const std::vector<float>& code) {
  const Eigen::Map<const Eigen::VectorXf> c(code.data(), static_cast<long>(code.size()));
  const size_t n = mlp.weights.size();
  long previous = 0;
  for (size_t i = 0; i < n; ++i) {
    const RowMatrix& w = mlp.weights[i];
    const bool last = i + 1 == n;
    Layer layer;
    layer.takesPoint = i == 0 || (!last && static_cast<int>(i) == mlp.skipLayer);
    const long hidden = i == 0 ? 0 : previous;
    const long inputs = hidden + (layer.takesPoint ? 3 : 0);
    layer.shape = {static_cast<int>(w.rows()), static_cast<int>(inputs), !last};
    const RowMatrix used = w.leftCols(inputs);  // [hidden | point]: the activation rows' order
    layer.weights.assign(used.data(), used.data() + used.size());
    Eigen::VectorXf bias = mlp.biases[i];
    if (layer.takesPoint) bias += w.middleCols(hidden + 3, mlp.codeDim) * c;
    layer.bias.assign(bias.data(), bias.data() + bias.size());
    widestInput_ = std::max(widestInput_, static_cast<size_t>(std::max<long>(inputs, w.rows())));
    previous = w.rows();
    layers_.push_back(std::move(layer));
  }
}

const float* PreparedMlp::forward(const float* points, size_t columns, MlpScratch& scratch) const {
  const size_t size = (widestInput_ + 3) * columns;
  if (scratch.a.size() < size) scratch.a.resize(size);
  if (scratch.b.size() < size) scratch.b.resize(size);
  float* in = scratch.a.data();
  float* out = scratch.b.data();
  const float* x = points;
  for (size_t i = 0; i < layers_.size(); ++i) {
    const Layer& layer = layers_[i];
    if (i > 0 && layer.takesPoint) {
      // The skip layer reads [h, p]: the point rows go right below the hidden ones.
      const size_t hidden = static_cast<size_t>(layer.shape.inputs - 3);
      std::copy(points, points + 3 * columns, in + hidden * columns);
    }
    denseLayer(layer.shape, layer.weights.data(), layer.bias.data(), x, out, columns);
    std::swap(in, out);
    x = in;
  }
  return x;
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

FieldEvaluator::FieldEvaluator(const FieldWeights& weights, const ShapeCode& code,
                               std::shared_ptr<const TemplateGrid> templateGrid)
    : FieldEvaluator(weights, code) {
  if (templateGrid && templateGrid->templateCode() != code.templateCode)
    throw InputError("shape code", "the template grid was built for another template code");
  grid_ = std::move(templateGrid);
}

std::shared_ptr<const TemplateGrid> FieldEvaluator::buildTemplateGrid(const FieldWeights& weights,
                                                                      const std::vector<float>& templateCode,
                                                                      const TemplateGridOptions& options,
                                                                      int threads) {
  ShapeCode templateOnly;
  templateOnly.templateCode = templateCode;
  templateOnly.deformed = false;
  const FieldEvaluator t(weights, templateOnly);
  return std::make_shared<const TemplateGrid>(threadedField(t, threads), templateCode, options);
}

void FieldEvaluator::evaluateBlock(const std::vector<Eigen::Vector3f>& points, size_t begin, size_t end, float* sdf,
                                   Eigen::Vector3f* offsets, MlpScratch& scratch, std::vector<float>& block) const {
  const size_t n = end - begin, columns = padded(n);
  block.assign(3 * columns, 0.f);  // padding columns are evaluated at the origin and ignored
  for (size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) block[a * columns + i] = points[begin + i][a];
  if (!code_.deformed) {
    const float* s = template_.forward(block.data(), columns, scratch);
    std::copy(s, s + n, sdf);
    if (offsets) std::fill(offsets, offsets + n, Eigen::Vector3f::Zero());
    return;
  }
  const float* d = deform_.forward(block.data(), columns, scratch);  // rows o_x, o_y, o_z, ds
  std::vector<float> correction(d + 3 * columns, d + 3 * columns + n);
  if (offsets)
    for (size_t i = 0; i < n; ++i) offsets[i] = {d[i], d[columns + i], d[2 * columns + i]};
  for (size_t a = 0; a < 3 * columns; ++a) block[a] += d[a];  // q = p + o
  if (grid_) {
    grid_->lookup(block.data(), columns, n, sdf);
    for (size_t i = 0; i < n; ++i) sdf[i] += correction[i];
    return;
  }
  const float* s = template_.forward(block.data(), columns, scratch);
  for (size_t i = 0; i < n; ++i) sdf[i] = s[i] + correction[i];
}

void FieldEvaluator::sdf(const std::vector<Eigen::Vector3f>& points, std::vector<float>& out) const {
  out.resize(points.size());
  MlpScratch scratch;
  std::vector<float> block;
  for (size_t begin = 0; begin < points.size(); begin += kBlock)
    evaluateBlock(points, begin, std::min(points.size(), begin + kBlock), out.data() + begin, nullptr, scratch, block);
}

std::vector<Eigen::Vector3f> FieldEvaluator::templateCoordinates(const std::vector<Eigen::Vector3f>& points) const {
  std::vector<Eigen::Vector3f> out(points.size());
  std::vector<float> sdf(kBlock);
  MlpScratch scratch;
  std::vector<float> block;
  for (size_t begin = 0; begin < points.size(); begin += kBlock) {
    const size_t end = std::min(points.size(), begin + kBlock);
    evaluateBlock(points, begin, end, sdf.data(), out.data() + begin, scratch, block);
    for (size_t i = begin; i < end; ++i) out[i] += points[i];
  }
  return out;
}

BatchedField FieldEvaluator::batched() const {
  return [this](const std::vector<Eigen::Vector3f>& pts, std::vector<float>& out) { sdf(pts, out); };
}

// Contiguous parts of each batch (the evaluator is read-only, so the parts share it).
BatchedField threadedField(const FieldEvaluator& field, int threads) {
  if (threads <= 1) return field.batched();
  return [&field, threads](const std::vector<Eigen::Vector3f>& pts, std::vector<float>& out) {
    out.resize(pts.size());
    const size_t minPart = 2048;
    const size_t parts = std::min<size_t>(static_cast<size_t>(threads), std::max<size_t>(1, pts.size() / minPart));
    if (parts <= 1) {
      field.sdf(pts, out);
      return;
    }
    const size_t step = (pts.size() + parts - 1) / parts;
    std::vector<std::thread> workers;
    for (size_t p = 1; p < parts; ++p)
      workers.emplace_back([&, p] {
        const size_t b = p * step, e = std::min(pts.size(), b + step);
        if (b >= e) return;
        std::vector<Eigen::Vector3f> part(pts.begin() + static_cast<long>(b), pts.begin() + static_cast<long>(e));
        std::vector<float> values;
        field.sdf(part, values);
        std::copy(values.begin(), values.end(), out.begin() + static_cast<long>(b));
      });
    std::vector<Eigen::Vector3f> first(pts.begin(), pts.begin() + static_cast<long>(std::min(step, pts.size())));
    std::vector<float> values;
    field.sdf(first, values);
    std::copy(values.begin(), values.end(), out.begin());
    for (auto& w : workers) w.join();
  };
}

}  // namespace dtf::field
