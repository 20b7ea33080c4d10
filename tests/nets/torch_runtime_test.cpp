#include <gtest/gtest.h>
#include <malloc.h>
#include <torch/torch.h>

#include "core/nets/torch_runtime.h"

TEST(TorchRuntime, ParsesDevicesAndRefusesNonsense) {
  EXPECT_TRUE(dtf::nets::parseDevice("cpu").is_cpu());
  EXPECT_THROW(dtf::nets::parseDevice("tpu"), std::invalid_argument);
  if (!torch::cuda::is_available()) EXPECT_THROW(dtf::nets::parseDevice("cuda"), std::invalid_argument);
}

TEST(TorchRuntime, ThreadCountIsApplied) {
  dtf::nets::configureTorchThreads(1);
  EXPECT_EQ(torch::get_num_threads(), 1);
}

#ifdef M_MMAP_THRESHOLD
// An activation-sized tensor (8 MB) must come from the heap, not from a mapping of its own that
// is unmapped on free and page-faulted in again by the next forward pass.
TEST(TorchRuntime, TensorSizedBlocksStayOnTheHeap) {
  dtf::nets::keepTensorMemoryOnTheHeap();
  const size_t mappedBefore = mallinfo2().hblks;
  {
    torch::Tensor activations = torch::ones({2 << 20}, torch::kFloat);
    EXPECT_EQ(mallinfo2().hblks, mappedBefore);
    EXPECT_FLOAT_EQ(activations.sum().item<float>(), float(2 << 20));
  }
}
#endif
