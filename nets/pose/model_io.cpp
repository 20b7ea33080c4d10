#include "nets/pose/model_io.h"

#include <fstream>

#include "core/common/atomic_file.h"
#include "core/common/category.h"
#include "core/common/error.h"
#include "core/common/json_file.h"
#include "nets/training/module_state.h"

namespace dtf::nets {

void savePoseModel(PoseNetwork& net, const std::filesystem::path& dir, const nlohmann::json& training) {
  std::filesystem::create_directories(dir);
  saveModuleState(*net, dir / "pose.pt");
  nlohmann::json sizes;
  torch::Tensor m = net->meanSizes().cpu();
  for (int c = 0; c < kNumCategories; ++c)
    sizes[categoryName(kCategories[c])] = {m[c][0].item<double>(), m[c][1].item<double>(), m[c][2].item<double>()};
  nlohmann::json j{{"format", "dtf-pose-1"},
                   {"config", net->config().toJson()},
                   {"template_code_dim", net->templateCodeDim()},
                   {"deformation_code_dim", net->deformationCodeDim()},
                   {"mean_sizes", sizes},
                   {"weights", "pose.pt"},
                   {"training", training}};
  writeBytesAtomically(dir / "pose_manifest.json", j.dump(2) + "\n");
}

PoseNetwork loadPoseModel(const std::filesystem::path& dir, torch::Device device) {
  const std::filesystem::path manifest = dir / "pose_manifest.json";
  if (!std::filesystem::exists(manifest))
    throw InputError(manifest.string(), "missing: not a pose model folder (train one with `dtf train pose`)");
  const nlohmann::json j = readJsonFile(manifest);
  if (j.value("format", "") != "dtf-pose-1") throw InputError(manifest.string(), "format is not dtf-pose-1");
  PoseConfig config = poseConfigFromJson(j.at("config"), manifest.string() + " config");
  PoseNetwork net(config, j.value("template_code_dim", 0), j.value("deformation_code_dim", 0));
  loadModuleState(*net, dir / j.value("weights", "pose.pt"), device);
  net->to(device);
  net->eval();
  return net;
}

}  // namespace dtf::nets
