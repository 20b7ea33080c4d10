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

// Sets torch's intra-op thread count (0: OMP_NUM_THREADS when set, else all cores) and keeps
// inter-op at 1; also calls keepTensorMemoryOnTheHeap and limitBlasThreads.
void configureTorchThreads(int threads);

// Sets OpenBLAS to one thread unless OPENBLAS_NUM_THREADS (or GOTO_NUM_THREADS) is set, in which
// case the user's count stays (why: see the definition). True when it changed the count; false
// with the variable set or without OpenBLAS in the process. Process-wide, idempotent.
bool limitBlasThreads();

// Makes glibc keep tensor-sized blocks (up to 128 MiB) on the heap for reuse instead of mapping
// and unmapping them on every allocation (why: see the definition). Process-wide, idempotent.
void keepTensorMemoryOnTheHeap();

}  // namespace dtf::nets
