#include "nets/field/model_io.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json_file.h"
#include "nets/training/module_state.h"
#include "nets/training/weights_check.h"

namespace dtf::nets {
namespace {

std::vector<float> rowOf(const torch::Tensor& t, long row) {
  torch::Tensor r = t[row].detach().to(torch::kCPU).contiguous();
  return std::vector<float>(r.data_ptr<float>(), r.data_ptr<float>() + r.numel());
}

// The manifest's codes are what the viewer and other tools read without libtorch, so they must be
// the weights' codes: a manifest copied from another training (or edited by hand) is refused
// rather than silently giving other shapes than the same model in `dtf`.
void checkManifestCodes(const nlohmann::json& m, FieldModel& model, const std::string& where) {
  auto check = [&](const nlohmann::json& values, const torch::Tensor& table, long row, const std::string& what) {
    const std::vector<float> truth = rowOf(table, row);
    if (!values.is_array() || values.size() != truth.size())
      throw InputError(where, what + " must be " + std::to_string(truth.size()) + " numbers (the size in field.pt)");
    for (size_t k = 0; k < truth.size(); ++k) {
      if (!values[k].is_number()) throw InputError(where, what + "[" + std::to_string(k) + "] is not a number");
      if (std::abs(values[k].get<double>() - truth[k]) > 1e-4 * (1 + std::abs(truth[k])))
        throw InputError(where, what + " differs from the code stored in the weights file: the manifest and the "
                                       "weights come from different trainings");
    }
  };
  if (!m.contains("category_codes") || !m.at("category_codes").is_object())
    throw InputError(where, "missing object 'category_codes' (one template code g per category)");
  for (int k = 0; k < kNumCategories; ++k) {
    const std::string name = categoryName(kCategories[k]);
    if (!m.at("category_codes").contains(name)) throw InputError(where, "category_codes has no entry for " + name);
    check(m.at("category_codes").at(name), model.net->categoryCodes, k, "category_codes." + name);
  }
  const auto& instances = m.at("instances");
  for (size_t i = 0; i < instances.size(); ++i) {
    const std::string name = "instance '" + instances[i].at("name").get<std::string>() + "'";
    for (const char* key : {"z", "v"}) {
      if (!instances[i].contains(key)) throw InputError(where, name + " has no code '" + key + "'");
      check(instances[i].at(key), std::string(key) == "z" ? model.net->templateCodes : model.net->deformCodes,
            static_cast<long>(i), name + " " + key);
    }
  }
}
}  // namespace

void saveFieldModel(FieldModel& model, const std::filesystem::path& dir, const nlohmann::json& training,
                    const std::string& weightsName, const std::string& manifestName) {
  std::filesystem::create_directories(dir);
  saveModuleState(*model.net, dir / weightsName);
  nlohmann::json m;
  m["format"] = "dtf-field-1";
  m["config"] = fieldConfigToJson(model.net->config);
  m["weights"] = weightsName;
  for (int k = 0; k < kNumCategories; ++k) m["category_codes"][categoryName(kCategories[k])] = rowOf(model.net->categoryCodes, k);
  m["instances"] = nlohmann::json::array();
  for (size_t i = 0; i < model.names.size(); ++i) {
    m["instances"].push_back({{"name", model.names[i]},
                              {"category", categoryName(model.categories[i])},
                              {"z", rowOf(model.net->templateCodes, static_cast<long>(i))},
                              {"v", rowOf(model.net->deformCodes, static_cast<long>(i))}});
  }
  if (!training.is_null()) m["training"] = training;
  writeBytesAtomically(dir / manifestName, m.dump(1) + "\n");
}

FieldModel loadFieldModel(const std::filesystem::path& dir, torch::Device device, const std::string& manifestName) {
  std::filesystem::path manifestFile = dir / manifestName;
  const std::string where = manifestFile.string();
  if (!std::filesystem::exists(manifestFile)) throw InputError(where, "no field model here (missing manifest)");
  const nlohmann::json m = readJsonFile(manifestFile);
  if (!m.is_object() || m.value("format", "") != "dtf-field-1")
    throw InputError(where, "not a field manifest (format must be \"dtf-field-1\")");
  if (!m.contains("config") || !m.contains("instances") || !m.at("instances").is_array())
    throw InputError(where, "manifest needs 'config' and an 'instances' array");
  FieldConfig config = fieldConfigFromJson(m.at("config"), where + " config");
  std::vector<std::string> names;
  std::vector<Category> categories;
  for (const auto& inst : m.at("instances")) {
    if (!inst.is_object() || !inst.contains("name") || !inst.contains("category") || !inst["name"].is_string() ||
        !inst["category"].is_string())
      throw InputError(where, "instance " + std::to_string(names.size()) + " needs a 'name' and a 'category'");
    auto c = categoryFromName(inst["category"].get<std::string>());
    if (!c || *c == Category::Distractor)
      throw InputError(where, "instance '" + inst["name"].get<std::string>() + "' has unknown category");
    names.push_back(inst["name"].get<std::string>());
    categories.push_back(*c);
  }
  FieldModel model(config, names, categories);
  loadModuleState(*model.net, dir / m.value("weights", "field.pt"), device);
  model.net->eval();
  checkManifestCodes(m, model, where);
  return model;
}

}  // namespace dtf::nets
