// The last check of every model loader: weights that load (right names, right shapes) may still
// be unusable. A NaN or an infinity anywhere makes every output NaN, which the detector's peak
// search and the pose stage pass on as confident nonsense (16 detections on a demo frame); a
// model whose every weight is zero (a wiped or never-trained file) answers the same for every
// input. Both are refused when the model is loaded, naming the file.
#pragma once
#include <torch/torch.h>

#include <filesystem>

namespace dtf::nets {

// Throws InputError(file, ...) naming the first parameter or buffer that holds a non-finite value
// (and how many it holds), or saying that every parameter tensor is zero.
void requireUsableWeights(torch::nn::Module& module, const std::filesystem::path& file);

}  // namespace dtf::nets
