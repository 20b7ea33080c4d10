#include "nets/field/query.h"

#include "core/common/error.h"
#include "core/field/field_mesh.h"
#include "core/field/field_weights.h"
#include "core/geometry/marching_cubes_dense.h"
#include "core/geometry/marching_cubes_sparse.h"
#include "nets/field/weights_export.h"

namespace dtf::nets {
namespace {

std::vector<float> row(const torch::Tensor& t, long i) {
  torch::Tensor r = t[i].detach().to(torch::kCPU).contiguous();
  return std::vector<float>(r.data_ptr<float>(), r.data_ptr<float>() + r.numel());
}

torch::Tensor codeTensor(const std::vector<float>& c, torch::Device device) {
  return torch::tensor(c).reshape({1, static_cast<long>(c.size())}).to(device);
}

torch::Tensor pointTensor(const Eigen::Vector3f* p, size_t n, torch::Device device) {
  // Eigen::Vector3f is three packed floats, so a vector of them is an [n, 3] float array.
  return torch::from_blob(const_cast<float*>(p->data()), {static_cast<long>(n), 3}, torch::kFloat32).to(device);
}

template <typename F>
void forEachBatch(size_t n, int batchSize, F&& f) {
  for (size_t b = 0; b < n; b += static_cast<size_t>(batchSize)) f(b, std::min(n, b + static_cast<size_t>(batchSize)) - b);
}

}  // namespace

FieldCode categoryTemplateCode(FieldModel& model, Category category) {
  return {category, false, row(model.net->categoryCodes, categoryIndex(category)), {}};
}

FieldCode instanceFieldCode(FieldModel& model, int instance) {
  Category c = model.categories.at(instance);
  return {c, true, row(model.net->categoryCodes, categoryIndex(c)), row(model.net->deformCodes, instance)};
}

FieldCode instanceTemplateCode(FieldModel& model, int instance) {
  return {model.categories.at(instance), false, row(model.net->templateCodes, instance), {}};
}

FieldCode interpolateCodes(const FieldCode& a, const FieldCode& b, float t) { return field::blendCodes(a, b, t); }

std::vector<float> evaluateField(FieldModel& model, const FieldCode& code, const std::vector<Eigen::Vector3f>& points,
                                 torch::Device device, int batchSize) {
  torch::NoGradGuard noGrad;
  model.net->to(device);
  torch::Tensor g = codeTensor(code.templateCode, device);
  torch::Tensor v = code.deformed ? codeTensor(code.deformCode, device) : torch::Tensor();
  std::vector<float> out(points.size());
  forEachBatch(points.size(), batchSize, [&](size_t start, size_t n) {
    torch::Tensor p = pointTensor(points.data() + start, n, device);
    torch::Tensor s = code.deformed ? model.net->deformedSdf(p, v, g).sdf : model.net->templateSdf(p, g);
    s = s.to(torch::kCPU).contiguous();
    std::copy(s.data_ptr<float>(), s.data_ptr<float>() + n, out.begin() + static_cast<long>(start));
  });
  return out;
}

BatchedField batchedField(FieldModel& model, const FieldCode& code, torch::Device device) {
  return [&model, code, device](const std::vector<Eigen::Vector3f>& pts, std::vector<float>& sdf) {
    sdf = evaluateField(model, code, pts, device);
  };
}

std::vector<Eigen::Vector3f> templateCoordinates(FieldModel& model, const FieldCode& code,
                                                 const std::vector<Eigen::Vector3f>& points, torch::Device device) {
  if (!code.deformed) return points;
  torch::NoGradGuard noGrad;
  model.net->to(device);
  torch::Tensor v = codeTensor(code.deformCode, device);
  std::vector<Eigen::Vector3f> out(points.size());
  forEachBatch(points.size(), 1 << 16, [&](size_t start, size_t n) {
    torch::Tensor p = pointTensor(points.data() + start, n, device);
    torch::Tensor q = (p + model.net->deformNet->forward(p, v).slice(1, 0, 3)).to(torch::kCPU).contiguous();
    std::memcpy(out[start].data(), q.data_ptr<float>(), n * 3 * sizeof(float));
  });
  return out;
}

TriangleMesh extractFieldMesh(FieldModel& model, const FieldCode& code, const FieldMeshOptions& options,
                              torch::Device device, MarchingCubesStats* stats) {
  if (device.is_cpu() && !options.libtorchEvaluator) {
    // On the CPU core/field's evaluator is several times faster than libtorch for the small
    // point batches of marching cubes, and gives the same triangles (field_plain_evaluator_test).
    const field::FieldWeights weights = field::parseFieldWeights(fieldWeightsBytes(model), "field model in memory");
    return field::extractShapeMesh(field::FieldEvaluator(weights, code),
                                   {options.resolution, options.sparse, options.lipschitzBound, 1, false}, stats);
  }
  MarchingCubesGrid grid;
  grid.resolution = options.resolution;
  BatchedField field = batchedField(model, code, device);
  if (!options.sparse) return marchingCubesDense(field, grid, 0.f, stats);
  SparseMarchingCubesOptions sparse;
  sparse.lipschitzBound = options.lipschitzBound;
  return marchingCubesSparse(field, grid, sparse, stats);
}

nlohmann::json fieldCodeToJson(const FieldCode& code) { return field::shapeCodeToJson(code); }

FieldCode fieldCodeFromJson(const nlohmann::json& j, const FieldModel& model, const std::string& where) {
  return field::shapeCodeFromJson(j, model.net->config.templateCodeDim, model.net->config.deformCodeDim, where);
}

}  // namespace dtf::nets
