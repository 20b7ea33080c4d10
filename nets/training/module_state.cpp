#include "nets/training/module_state.h"

#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "nets/training/weights_check.h"

namespace dtf::nets {
namespace {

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
  requireUsableWeights(module, file);
  module.to(device);
}

}  // namespace dtf::nets
