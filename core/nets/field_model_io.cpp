#include "core/nets/field_model_io.h"

#include <fstream>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace dtf::nets {
namespace {

std::vector<float> rowOf(const torch::Tensor& t, long row) {
  torch::Tensor r = t[row].detach().to(torch::kCPU).contiguous();
  return std::vector<float>(r.data_ptr<float>(), r.data_ptr<float>() + r.numel());
}

std::string shapeText(const torch::Tensor& t) {
  std::ostringstream s;
  s << t.sizes();
  return s.str();
}

std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

}  // namespace

void saveModuleState(torch::nn::Module& module, const std::filesystem::path& file) {
  writeFileAtomically(file, [&](const std::filesystem::path& tmp) {
    torch::serialize::OutputArchive archive;
    module.save(archive);
    archive.save_to(tmp.string());
  });
}

void loadModuleState(torch::nn::Module& module, const std::filesystem::path& file, torch::Device device) {
  if (!std::filesystem::exists(file)) throw InputError(file.string(), "no such weights file");
  // Module::load replaces tensors whatever their shape, so the shapes are recorded and checked here.
  std::vector<std::pair<std::string, std::vector<int64_t>>> expected;
  for (const auto& item : module.named_parameters()) expected.emplace_back(item.key(), item.value().sizes().vec());
  for (const auto& item : module.named_buffers()) expected.emplace_back(item.key(), item.value().sizes().vec());
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(file.string(), device);
    module.load(archive);
  } catch (const c10::Error& e) {
    throw InputError(file.string(), "cannot read weights (truncated, or not saved from this model): " +
                                        firstLine(e.what_without_backtrace()));
  }
  auto params = module.named_parameters();
  auto buffers = module.named_buffers();
  for (const auto& [name, sizes] : expected) {
    const torch::Tensor* t = params.find(name);
    if (!t) t = buffers.find(name);
    if (!t || t->sizes().vec() != sizes) {
      std::ostringstream s;
      s << "tensor '" << name << "' has shape " << (t ? shapeText(*t) : "?") << " but the config needs "
        << c10::IntArrayRef(sizes) << " (weights and config do not match)";
      throw InputError(file.string(), s.str());
    }
  }
  module.to(device);
}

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
  std::ifstream in(manifestFile);
  if (!in) throw InputError(where, "no field model here (missing manifest)");
  nlohmann::json m;
  try {
    in >> m;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where, std::string("not valid JSON (truncated?): ") + e.what());
  }
  if (!m.is_object() || m.value("format", "") != "dtf-field-1")
    throw InputError(where, "not a field manifest (format must be \"dtf-field-1\")");
  if (!m.contains("config") || !m.contains("instances") || !m["instances"].is_array())
    throw InputError(where, "manifest needs 'config' and an 'instances' array");
  FieldConfig config = fieldConfigFromJson(m["config"], where + " config");
  std::vector<std::string> names;
  std::vector<Category> categories;
  for (const auto& inst : m["instances"]) {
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
  return model;
}

}  // namespace dtf::nets
