#include "nets/training/checkpoint.h"

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/json_file.h"
#include "nets/training/module_state.h"

namespace dtf::nets {

void saveTrainingCheckpoint(torch::nn::Module& net, torch::optim::Adam& optimizer, const std::filesystem::path& dir,
                            const CheckpointState& state) {
  std::filesystem::create_directories(dir);
  saveModuleState(net, dir / "model.pt");
  writeFileAtomically(dir / "optimizer.pt", [&](const std::filesystem::path& tmp) { torch::save(optimizer, tmp.string()); });
  writeBytesAtomically(dir / "state.json",
                       nlohmann::json{{"step", state.step}, {"seconds", state.seconds}, {"window", state.window}}.dump() +
                           "\n");
}

std::optional<CheckpointState> loadTrainingCheckpoint(torch::nn::Module& net, torch::optim::Adam& optimizer,
                                                      const std::filesystem::path& dir, torch::Device device) {
  const std::filesystem::path stateFile = dir / "state.json";
  if (!std::filesystem::exists(stateFile)) return std::nullopt;
  const nlohmann::json j = readJsonFile(stateFile);
  CheckpointState state;
  try {
    state.step = j.at("step").get<int64_t>();
    state.seconds = j.value("seconds", 0.0);
    state.window = j.value("window", std::vector<double>{});
  } catch (const nlohmann::json::exception&) {
    throw InputError(stateFile.string(), "needs a whole-number \"step\" (and \"window\", when there, a list of numbers)");
  }
  loadModuleState(net, dir / "model.pt", device);
  try {
    torch::load(optimizer, (dir / "optimizer.pt").string());
  } catch (const c10::Error&) {
    throw InputError((dir / "optimizer.pt").string(), "cannot be read as the optimizer's state");
  }
  return state;
}

}  // namespace dtf::nets
