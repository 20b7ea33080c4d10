#include "nets/field/weights_export.h"

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"

namespace dtf::nets {
namespace {

void appendFloats(std::string& out, const torch::Tensor& t) {
  torch::Tensor c = t.detach().to(torch::kCPU, torch::kFloat32).contiguous();
  out.append(reinterpret_cast<const char*>(c.data_ptr<float>()), static_cast<size_t>(c.numel()) * sizeof(float));
}

nlohmann::json describe(CodedMlpImpl& mlp, int codeDim) {
  nlohmann::json layers = nlohmann::json::array();
  for (const auto& l : mlp.layers()) layers.push_back({{"in", l->weight.size(1)}, {"out", l->weight.size(0)}});
  return {{"code_dim", codeDim}, {"skip_layer", mlp.skipLayer()}, {"activation", "relu"}, {"layers", layers}};
}

}  // namespace

void exportFieldWeights(FieldModel& model, const std::filesystem::path& file) {
  writeBytesAtomically(file, fieldWeightsBytes(model));
}

std::string fieldWeightsBytes(FieldModel& model) {
  auto& net = *model.net;
  std::vector<std::string> cats;
  for (Category c : model.categories) cats.push_back(categoryName(c));
  nlohmann::json header{{"format", "dtf-field-weights-1"},
                        {"template", describe(*net.templateNet, net.config.templateCodeDim)},
                        {"deformation", describe(*net.deformNet, net.config.deformCodeDim)},
                        {"instances", model.names},
                        {"instance_categories", cats},
                        {"category_order", {"bottle", "bowl", "camera", "can", "laptop", "mug"}},
                        {"sdf_clamp", net.config.sdfClamp}};
  std::string text = header.dump();
  text.resize((text.size() + 3) / 4 * 4, ' ');  // float data 4-byte aligned
  std::string out = "DTFFLD01";
  uint32_t n = static_cast<uint32_t>(text.size());
  out.append(reinterpret_cast<const char*>(&n), 4);
  out += text;
  for (auto* mlp : {&*net.templateNet, &*net.deformNet})
    for (const auto& l : mlp->layers()) {
      appendFloats(out, l->weight);
      appendFloats(out, l->bias);
    }
  appendFloats(out, net.categoryCodes);
  appendFloats(out, net.templateCodes);
  appendFloats(out, net.deformCodes);
  return out;
}

std::shared_ptr<const field::FieldWeights> plainFieldWeights(FieldModel& model) {
  return std::make_shared<const field::FieldWeights>(field::parseFieldWeights(fieldWeightsBytes(model), "field model in memory"));
}

}  // namespace dtf::nets
