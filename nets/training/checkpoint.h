// The resumable state of the pose and point-classifier trainers: dir/model.pt (module state),
// dir/optimizer.pt (Adam's moments) and dir/state.json ({"step", "seconds"}), written last so a
// checkpoint counts only once its step is named.
#pragma once
#include <torch/torch.h>

#include <filesystem>
#include <optional>
#include <vector>

namespace dtf::nets {

struct CheckpointState {
  int64_t step = 0;
  double seconds = 0;  // training time up to that step, summed over resumed runs
  // The trainer's loss-log window in progress (its sums and step count, in the trainer's order),
  // so that a run stopped between two log rows logs the next row as the uninterrupted run would.
  std::vector<double> window;
};

void saveTrainingCheckpoint(torch::nn::Module& net, torch::optim::Adam& optimizer, const std::filesystem::path& dir,
                            const CheckpointState& state);

// Loads dir's checkpoint into net and optimizer; nullopt (and nothing loaded) when dir has none.
// Throws InputError naming the file when one is there but unreadable or of other shapes.
std::optional<CheckpointState> loadTrainingCheckpoint(torch::nn::Module& net, torch::optim::Adam& optimizer,
                                                      const std::filesystem::path& dir, torch::Device device);

}  // namespace dtf::nets
