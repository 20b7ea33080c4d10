#include "core/nets/torch_runtime.h"

#include <malloc.h>
#include <torch/torch.h>

#include <stdexcept>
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

void configureTorchThreads(int threads) {
  keepTensorMemoryOnTheHeap();
  if (threads < 0 || threads > 512)
    throw std::invalid_argument("--threads must be 0 (all cores) or 1..512, got " + std::to_string(threads));
  int n = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  torch::set_num_threads(n);
  static bool interopSet = false;  // libtorch allows setting inter-op threads only once per process
  if (!interopSet) {
    torch::set_num_interop_threads(1);
    interopSet = true;
  }
}

}  // namespace dtf::nets
