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

// Sets torch's intra-op thread count (0 = all cores) and keeps inter-op at 1; also calls
// keepTensorMemoryOnTheHeap.
void configureTorchThreads(int threads);

// Makes glibc keep tensor-sized blocks (up to 128 MiB) on the heap for reuse instead of mapping
// and unmapping them on every allocation (why: see the definition). Process-wide, idempotent.
void keepTensorMemoryOnTheHeap();

}  // namespace dtf::nets
