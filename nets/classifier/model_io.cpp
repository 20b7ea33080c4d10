#include "nets/classifier/model_io.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json_file.h"
#include "nets/training/module_state.h"

namespace dtf::nets {

void savePointClassifier(PointClassifier& net, const std::filesystem::path& dir, const nlohmann::json& training) {
  std::filesystem::create_directories(dir);
  saveModuleState(*net, dir / "classifier.pt");
  nlohmann::json j{{"format", "dtf-classifier-1"},
                   {"config", net->config().toJson()},
                   {"weights", "classifier.pt"},
                   {"training", training}};
  // Written last, so a folder whose manifest names the weights has them.
  writeBytesAtomically(dir / "classifier_manifest.json", j.dump(2) + "\n");
}

PointClassifier loadPointClassifier(const std::filesystem::path& dir, torch::Device device) {
  const std::filesystem::path manifest = dir / "classifier_manifest.json";
  if (!std::filesystem::exists(manifest))
    throw InputError(manifest.string(), "missing: not a point classifier folder (train one with `dtf train classifier`)");
  const nlohmann::json j = readJsonFile(manifest);
  if (!j.is_object() || j.value("format", "") != "dtf-classifier-1")
    throw InputError(manifest.string(), "format is not dtf-classifier-1");
  if (!j.contains("config")) throw InputError(manifest.string(), "has no config");
  PointClassifier net(pointClassifierConfigFromJson(j.at("config"), manifest.string() + " config"));
  const nlohmann::json& weights = j.contains("weights") ? j.at("weights") : nlohmann::json("classifier.pt");
  if (!weights.is_string()) throw InputError(manifest.string(), "weights must be a file name");
  loadModuleState(*net, dir / weights.get<std::string>(), device);
  net->to(device);
  net->eval();
  return net;
}

}  // namespace dtf::nets
