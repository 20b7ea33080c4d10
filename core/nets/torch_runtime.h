// Process-wide libtorch settings: which device to run on and how many threads to use. On a 2-core
// laptop, torch's intra-op threads and OpenBLAS's own threads oversubscribe the cores unless
// they are set together, so every program calls configureTorchThreads once at start.
#pragma once
#include <torch/types.h>

#include <string>

namespace dtf::nets {

// Parses "cpu" or "cuda" (or "cuda:N"); throws std::invalid_argument for anything else and
// InputError-style message when CUDA is asked for but this libtorch build has none.
torch::Device parseDevice(const std::string& name);

// Sets torch's intra-op thread count (0 = all cores) and keeps inter-op at 1.
void configureTorchThreads(int threads);

}  // namespace dtf::nets
