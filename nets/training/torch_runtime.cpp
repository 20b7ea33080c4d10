#include "nets/training/torch_runtime.h"

#include <dlfcn.h>
#include <malloc.h>
#include <torch/torch.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

namespace dtf::nets {

torch::Device parseDevice(const std::string& name) {
  if (name == "cpu") return torch::Device(torch::kCPU);
  if (name.rfind("cuda", 0) == 0) {
    if (!torch::cuda::is_available())
      throw std::invalid_argument("--device " + name + ": this libtorch build has no usable CUDA device");
    return torch::Device(name);
  }
  throw std::invalid_argument("--device must be cpu or cuda[:N], got '" + name + "'");
}

void keepTensorMemoryOnTheHeap() {
#ifdef M_MMAP_THRESHOLD
  // glibc serves every block above its mmap threshold (128 KiB until a large block is freed) with
  // a fresh mmap, and gives it back on free: each forward pass then page-faults its activations
  // in anew. On this project's pose network (a few MB per layer for six objects) that was 9 ms
  // per object instead of 2 (`dtf bench`, 2 cores). Blocks up to 128 MiB now come from the heap
  // and stay there for reuse; the heap top is trimmed only above 256 MiB free.
  mallopt(M_MMAP_THRESHOLD, 128 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

namespace {

// A positive integer environment variable, or 0 when it is unset or not one.
int positiveEnvironmentCount(const char* name) {
  const char* value = std::getenv(name);
  if (!value || !*value) return 0;
  char* end = nullptr;
  const long n = std::strtol(value, &end, 10);
  return *end == '\0' && n > 0 && n <= 512 ? static_cast<int>(n) : 0;
}

}  // namespace

bool limitBlasThreads() {
  // OpenBLAS reads its environment once, when the library loads, and then keeps one thread per
  // core. Its matrix products here run inside torch's own intra-op threads, so each of them
  // starting OpenBLAS's threads oversubscribes the cores: `dtf bench --end-to-end-only` on 2 cores
  // ran at 8-10 FPS by default against 15-16 FPS with OPENBLAS_NUM_THREADS=1. The setter is looked
  // up at run time so that a build against another BLAS (or none) still links.
  if (std::getenv("OPENBLAS_NUM_THREADS") || std::getenv("GOTO_NUM_THREADS")) return false;  // the user's choice
  using SetThreads = void (*)(int);
  auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (!set) return false;
  set(1);
  return true;
}

void configureTorchThreads(int threads) {
  keepTensorMemoryOnTheHeap();
  limitBlasThreads();
  if (threads < 0 || threads > 512)
    throw std::invalid_argument("--threads must be 0 (all cores) or 1..512, got " + std::to_string(threads));
  // 0: OMP_NUM_THREADS when the user set it, else every core.
  const int fromEnvironment = positiveEnvironmentCount("OMP_NUM_THREADS");
  int n = threads > 0          ? threads
          : fromEnvironment > 0 ? fromEnvironment
                                : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  torch::set_num_threads(n);
  static bool interopSet = false;  // libtorch allows setting inter-op threads only once per process
  if (!interopSet) {
    torch::set_num_interop_threads(1);
    interopSet = true;
  }
}

}  // namespace dtf::nets
