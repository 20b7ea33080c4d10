#include <dlfcn.h>
#include <gtest/gtest.h>
#include <malloc.h>
#include <torch/torch.h>

#include "nets/training/torch_runtime.h"

TEST(TorchRuntime, ParsesDevicesAndRefusesNonsense) {
  EXPECT_TRUE(dtf::nets::parseDevice("cpu").is_cpu());
  EXPECT_THROW(dtf::nets::parseDevice("tpu"), std::invalid_argument);
  if (!torch::cuda::is_available()) EXPECT_THROW(dtf::nets::parseDevice("cuda"), std::invalid_argument);
}

TEST(TorchRuntime, ThreadCountIsApplied) {
  dtf::nets::configureTorchThreads(1);
  EXPECT_EQ(torch::get_num_threads(), 1);
}

// The program, not the user's environment, makes the fast configuration the default: OpenBLAS
// at one thread under torch's threads, unless OPENBLAS_NUM_THREADS says otherwise.
TEST(TorchRuntime, OpenBlasRunsOneThreadUnlessTheUserSetsIt) {
  using SetThreads = void (*)(int);
  using GetThreads = int (*)();
  auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  auto get = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  if (!set || !get) GTEST_SKIP() << "this libtorch does not use OpenBLAS";
  const char* saved = std::getenv("OPENBLAS_NUM_THREADS");
  const std::string savedValue = saved ? saved : "";
  unsetenv("OPENBLAS_NUM_THREADS");
  set(2);
  ASSERT_EQ(get(), 2);
  dtf::nets::configureTorchThreads(1);
  EXPECT_EQ(get(), 1);
  set(2);
  EXPECT_TRUE(dtf::nets::limitBlasThreads());
  EXPECT_EQ(get(), 1);
  // An explicit count is the user's.
  setenv("OPENBLAS_NUM_THREADS", "2", 1);
  set(2);
  EXPECT_FALSE(dtf::nets::limitBlasThreads());
  dtf::nets::configureTorchThreads(1);
  EXPECT_EQ(get(), 2);
  set(1);
  if (saved)
    setenv("OPENBLAS_NUM_THREADS", savedValue.c_str(), 1);
  else
    unsetenv("OPENBLAS_NUM_THREADS");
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
