// A module's weights in one file (model folders and training checkpoints): written atomically, and
// read back only when every tensor has the shape the module expects and every weight is usable.
#pragma once
#include <torch/torch.h>

#include <filesystem>

namespace dtf::nets {

void saveModuleState(torch::nn::Module& module, const std::filesystem::path& file);
// Throws InputError naming the file when it is missing, unreadable, of other shapes than the
// module's tensors, or holds non-finite or all-zero weights (requireUsableWeights).
void loadModuleState(torch::nn::Module& module, const std::filesystem::path& file, torch::Device device);

}  // namespace dtf::nets
